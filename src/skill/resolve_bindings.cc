// Pass 4: the ports that read another instance's output (`command: wiggle`) resolved. The named
// instance exists and has the port's type, and runs in every state its reader runs in.
#include <fmt/format.h>

#include <algorithm>

#include "passes.h"

namespace smp::skill {
namespace {

void bind_instance(const PrimitiveSchema& p, SkillFileContext& c, SkillDefinition& def,
                   std::size_t index) {
  const std::vector<std::string> names = user_instance_names(def);
  for (const PortInfo& port : def.instances[index].info->inputs) {
    if (port.instance_type.empty()) continue;
    const std::string reader = instance_what(def.instances[index]);
    const auto b = std::find_if(p.body.begin(), p.body.end(),
                                [&](const ParamSchema& x) { return x.name == port.name; });
    if (b == p.body.end()) {
      c.values.error(p.name_node, fmt::format("{}: missing required key '{}' (the {} instance it "
                                              "reads)",
                                              reader, port.name, port.instance_type));
      continue;
    }
    const std::string what = fmt::format("{}: '{}'", reader, port.name);
    const std::string name = b->value.IsScalar() ? b->value.Scalar() : "";
    const auto bound = find_user_instance(def, name);
    if (!bound && c.untyped.count(name)) continue;  // its type's error says it all
    if (!bound) {
      c.values.error(b->value, fmt::format("{}: undefined primitive '{}'{}", what, name,
                                           did_you_mean(name, names)));
      continue;
    }
    const std::string_view type = def.instances[*bound].info->type;
    if (type != port.instance_type) {
      c.values.error(b->value, fmt::format("{}: '{}' is a {}; expected a {}", what, name, type,
                                           port.instance_type));
      continue;
    }
    def.instances[index].bindings.push_back(*bound);
  }
}

// A bound instance's output is only computed where it runs: it must run wherever its reader does.
void check_bound_instances_run(const SkillDefinition& def, Diagnostics& d) {
  for (const StateDef& state : def.states) {
    for (std::size_t i : state.run) {
      for (std::size_t bound : def.instances[i].bindings) {
        if (std::find(state.run.begin(), state.run.end(), bound) != state.run.end()) continue;
        d.error(state.where,
                fmt::format("state '{}': primitive '{}' reads '{}', which does not "
                            "run in this state",
                            state.name, def.instances[i].name, def.instances[bound].name));
      }
    }
  }
}

}  // namespace

void resolve_bindings(const SkillFileSchema& schema, SkillFileContext& c, SkillDefinition& def) {
  for (const PrimitiveSchema& p : schema.primitives) {
    if (p.role != InstanceRole::kPrimitive) continue;
    if (const auto index = find_user_instance(def, p.name)) bind_instance(p, c, def, *index);
  }
  check_bound_instances_run(def, c.diagnostics);
}

}  // namespace smp::skill
