#include "smp/report/skill_correlations.h"

#include <cmath>
#include <cstdlib>
#include <variant>

#include "smp/skill/loader.h"
#include "smp/skill/overrides.h"
#include "smp/trace/trace_header.h"

namespace smp::report {
namespace {

// The value an instance has for the parameter `name`: the file's, else the type's default.
const ParamValue* param(const skill::InstanceDef& def, std::string_view name) {
  for (std::size_t i = 0; i < def.info->params.size(); ++i) {
    if (def.info->params[i].name != name) continue;
    for (const auto& [index, value] : def.values)
      if (index == i) return &value;
    return &def.info->params[i].default_value;
  }
  return nullptr;
}

// The instance bound to the first port of `instance_type`, or nothing.
const skill::InstanceDef* bound(const skill::SkillDefinition& skill, const skill::InstanceDef& def,
                                std::string_view instance_type) {
  std::size_t k = 0;  // bindings follow the ports that read an instance, in port order
  for (const PortInfo& port : def.info->inputs) {
    if (port.instance_type.empty()) continue;
    if (port.instance_type == instance_type && k < def.bindings.size())
      return &skill.instances[def.bindings[k]];
    ++k;
  }
  return nullptr;
}

// 'x', 'y' or 'z' of the largest linear amplitude component; nothing when all are zero.
std::optional<char> linear_axis(const skill::InstanceDef& dither) {
  const ParamValue* v = param(dither, "linear_amplitude");
  if (v == nullptr || !std::holds_alternative<Vec3>(*v)) return std::nullopt;
  const Vec3& a = std::get<Vec3>(*v);
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(a[k]) > std::abs(a[best])) best = k;
  if (!(std::abs(a[best]) > 0.0)) return std::nullopt;
  return static_cast<char>('x' + best);
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

}  // namespace

std::vector<SkillCorrelation> skill_correlations(const skill::SkillDefinition& skill) {
  std::vector<SkillCorrelation> out;
  for (const skill::InstanceDef& def : skill.instances) {
    if (def.info == nullptr || def.info->type != "correlation") continue;
    SkillCorrelation c;
    c.instance = def.name;
    c.column = def.name + ".value";
    if (const ParamValue* t = param(def, "threshold"); t && std::holds_alternative<double>(*t))
      c.threshold = std::get<double>(*t);
    if (const ParamValue* x = param(def, "crossing");
        x && std::holds_alternative<std::string_view>(*x))
      c.below = std::get<std::string_view>(*x) != "above";
    if (const skill::InstanceDef* dither = bound(skill, def, "dither")) {
      c.dither = dither->name;
      c.axis = linear_axis(*dither);
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::optional<skill::SkillDefinition> trace_skill(const Trace& trace, std::string* why) {
  const std::vector<std::string> lines = header_values(trace.header, "skill-file");
  if (lines.empty()) return std::nullopt;
  std::string bad;
  const auto overrides = skill::parse_overrides(header_values(trace.header, "set"), &bad);
  if (!overrides) {
    if (why != nullptr) *why = "the recorded --set '" + bad + "' is not name=value";
    return std::nullopt;
  }
  skill::SkillLoad load = skill::load_skill_text(joined(lines), trace.path + " (skill-file)",
                                                 skill::split_overrides(*overrides).skill);
  if (!load.skill) {
    if (why != nullptr) *why = load.diagnostics.text();
    return std::nullopt;
  }
  return std::move(load.skill);
}

}  // namespace smp::report
