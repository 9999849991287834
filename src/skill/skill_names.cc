// How the passes name instances in messages and find them by name (setup only).
#include <fmt/format.h>

#include <algorithm>

#include "passes.h"
#include "smp/primitives/catalog.h"

namespace smp::skill {

const std::vector<std::string> kSensingStages{"gravity_compensation", "tare", "low_pass"};

std::vector<std::string> user_primitive_types() {
  std::vector<std::string> v;
  for (const PrimitiveInfo* p : primitive_catalog()) {
    const bool stage = std::find(kSensingStages.begin(), kSensingStages.end(),
                                 std::string(p->type)) != kSensingStages.end();
    if (p->output == OutputKind::kSensing && p->sink == ActionSink::kNone && stage) continue;
    v.emplace_back(p->type);
  }
  return v;
}

std::string instance_what(const InstanceDef& inst) {
  if (inst.role == InstanceRole::kSensing) return fmt::format("sensing '{}'", inst.info->type);
  return fmt::format("primitive '{}' ({})", inst.name, inst.info->type);
}

std::vector<std::string> user_instance_names(const SkillDefinition& def) {
  std::vector<std::string> names;
  for (const InstanceDef& inst : def.instances) {
    if (inst.role == InstanceRole::kPrimitive) names.push_back(inst.name);
  }
  std::sort(names.begin(), names.end());  // the hints' order for names equally close
  return names;
}

std::optional<std::size_t> find_user_instance(const SkillDefinition& def, const std::string& name) {
  for (std::size_t i = 0; i < def.instances.size(); ++i) {
    if (def.instances[i].role == InstanceRole::kPrimitive && def.instances[i].name == name)
      return i;
  }
  return std::nullopt;
}

}  // namespace smp::skill
