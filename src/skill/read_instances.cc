// Pass 3b: every instance's primitive type and parameter values (SI, `$name` resolved), the
// sensing chain's stages into their places in the chain.
#include <fmt/format.h>

#include <algorithm>

#include "passes.h"
#include "smp/primitives/catalog.h"

namespace smp::skill {
namespace {

// The type a user's instance names, or nothing (and why) when it is not one it may declare.
const PrimitiveInfo* user_type(const PrimitiveSchema& p, SkillFileContext& c) {
  const PrimitiveInfo* info = find_primitive(p.type);
  const auto types = user_primitive_types();
  if (info != nullptr && std::find(types.begin(), types.end(), p.type) == types.end()) {
    c.values.error(p.type_node, fmt::format("{}: '{}' belongs in the skill's 'sensing' section, "
                                            "not among the primitives",
                                            p.what, p.type));
    return nullptr;
  }
  if (info == nullptr) {
    const std::string hint = did_you_mean(p.type, types);
    c.values.error(p.type_node,
                   fmt::format("{}: unknown primitive type '{}'{}", p.what, p.type,
                               hint.empty() ? "; expected one of " + one_of(types) : hint));
  }
  return info;
}

InstanceDef instance_of(const PrimitiveSchema& p, const PrimitiveInfo* info, SkillFileContext& c) {
  InstanceDef inst;
  inst.name = p.name;
  inst.info = info;
  inst.where = c.values.loc(p.name_node);
  inst.role = p.role;
  return inst;
}

// The keys of a user's instance that are not parameters: its type and the ports that name the
// instance they read (resolve_bindings reads those).
std::vector<std::string> non_parameters(const PrimitiveSchema& p, const PrimitiveInfo& info) {
  if (p.role != InstanceRole::kPrimitive) return {};
  std::vector<std::string> keys{"type"};
  for (const PortInfo& port : info.inputs) {
    if (!port.instance_type.empty()) keys.emplace_back(port.name);
  }
  return keys;
}

// The parameter values of one instance. A hidden instance's fields were checked by parse (its
// keys and required ones, in the file's words) and are not recorded as places: a trial-build
// error on them is reported at the `timeout:` or `distance:` itself.
void read_values(const PrimitiveSchema& p, SkillFileContext& c, InstanceDef& inst,
                 ParamPlaces& places) {
  const bool hidden = p.role == InstanceRole::kHidden;
  const std::string what = p.role == InstanceRole::kPrimitive ? instance_what(inst) : p.what;
  const auto& params = inst.info->params;
  const std::vector<std::string> skip = non_parameters(p, *inst.info);
  std::vector<std::string> allowed = skip;
  for (const ParamInfo& info : params) allowed.emplace_back(info.name);
  for (const ParamSchema& e : p.body) {
    if (std::find(skip.begin(), skip.end(), e.name) != skip.end()) continue;
    const auto it = std::find_if(params.begin(), params.end(),
                                 [&](const ParamInfo& info) { return info.name == e.name; });
    if (it == params.end()) {
      const std::string hint = did_you_mean(e.shown, allowed);
      c.values.error(e.key_node,
                     fmt::format("{}: unknown parameter '{}'{}", what, e.shown,
                                 hint.empty() ? "; it takes " + one_of(allowed) : hint));
      continue;
    }
    const auto value =
        c.values.entry_param(e.key_node, e.value, *it, fmt::format("{}: '{}'", what, e.shown));
    if (!value) continue;
    inst.values.emplace_back(static_cast<std::size_t>(it - params.begin()), *value);
    if (!hidden) places[{inst.name, e.name}] = c.values.loc(e.key_node);
  }
  if (hidden) return;
  for (const ParamInfo& info : params) {
    if (!info.required) continue;
    const bool given = std::any_of(p.body.begin(), p.body.end(),
                                   [&](const ParamSchema& e) { return e.name == info.name; });
    if (!given) {
      c.diagnostics.error(inst.where, fmt::format("{}: missing required parameter '{}' ({})", what,
                                                  info.name, info.doc));
    }
  }
}

void read_sensing(const std::vector<PrimitiveSchema>& stages, SkillFileContext& c,
                  SensingDef& sensing, ParamPlaces& places) {
  for (const PrimitiveSchema& stage : stages) {
    const bool gravity = stage.type == "gravity_compensation", tare = stage.type == "tare";
    InstanceDef& inst = gravity ? sensing.gravity_compensation
                        : tare  ? sensing.tare_def
                                : sensing.low_pass_def;
    inst = instance_of(stage, find_primitive(stage.type), c);
    read_values(stage, c, inst, places);
    (gravity ? sensing.gravity : tare ? sensing.tare : sensing.low_pass) = true;
  }
}

}  // namespace

// The skill parameters a node names ("$speed", also inside sequences and mappings), marked used.
void mark_used(const YAML::Node& n, SkillFileContext& c) {
  if (n.IsScalar() && n.Scalar().starts_with('$')) {
    const auto it = c.values.parameters().find(n.Scalar().substr(1));
    if (it != c.values.parameters().end()) it->second.used = true;
  } else if (n.IsSequence() || n.IsMap()) {
    for (const auto& item : n) mark_used(n.IsMap() ? item.second : item, c);
  }
}

void read_instances(const SkillFileSchema& schema, SkillFileContext& c, SkillDefinition& def,
                    ParamPlaces& places) {
  read_sensing(schema.sensing, c, def.sensing, places);
  // Every type first, so that the values' messages come after all the types' ones.
  std::vector<const PrimitiveSchema*> typed;  // the schema of def.instances[i]
  for (const PrimitiveSchema& p : schema.primitives) {
    const PrimitiveInfo* info =
        p.role == InstanceRole::kPrimitive ? user_type(p, c) : find_primitive(p.type);
    if (info == nullptr) {  // reported: what names it or what it names is not reported again
      c.untyped.insert(p.name);
      for (const ParamSchema& e : p.body) mark_used(e.value, c);
      continue;
    }
    def.instances.push_back(instance_of(p, info, c));
    typed.push_back(&p);
  }
  for (std::size_t i = 0; i < typed.size(); ++i)
    read_values(*typed[i], c, def.instances[i], places);
}

}  // namespace smp::skill
