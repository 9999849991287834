// The skill's parameters (`parameters:`, what `$name` refers to) and the command line's
// `--set name=value` overrides of them, into the context's values reader.
#include <fmt/format.h>

#include "passes.h"

namespace smp::skill {

void read_skill_parameters(const std::vector<SkillParameterSchema>& parameters,
                           const std::vector<Override>& overrides, SkillFileContext& c) {
  auto& params = c.values.parameters();
  for (const SkillParameterSchema& p : parameters) {
    params[p.name] = config::SkillParameter{p.value, c.values.loc(p.value), "", false};
  }
  for (const Override& o : overrides) {
    const std::string origin = fmt::format("--set {}={}", o.name, o.value);
    auto it = params.find(o.name);
    if (it == params.end()) {
      std::vector<std::string> names;
      for (const auto& [k, _] : params) names.push_back(k);
      c.diagnostics.error({origin, 0, 0}, fmt::format("unknown skill parameter '{}'{}", o.name,
                                                      did_you_mean(o.name, names)));
      continue;
    }
    try {
      YAML::Node v = YAML::Load(o.value);
      if (!v.IsScalar() && !v.IsSequence()) {
        throw YAML::Exception(YAML::Mark::null_mark(), "not a value");
      }
      it->second.value = v;
      it->second.override = origin;
    } catch (const YAML::Exception& e) {
      c.diagnostics.error({origin, 0, 0}, fmt::format("the value '{}' is not a number, quantity, "
                                                      "true/false, name or list ({})",
                                                      o.value, e.msg));
    }
  }
}

}  // namespace smp::skill
