#include "tune_skill_check.h"

#include <fmt/format.h>

#include "smp/config/units.h"
#include "smp/config/yaml_text.h"
#include "smp/skill/loader.h"

namespace smp::montecarlo {

void check_search_against_skill(TuneDefinition& t, Diagnostics& d) {
  const auto text = config::read_config_file(t.skill, d, "a skill file");
  if (!text) return;
  const auto root = config::parse_yaml(*text, t.skill, d, "a skill file");
  if (!root) return;
  const YAML::Node params = root->IsMap() ? (*root)["parameters"] : YAML::Node();
  std::vector<std::string> names;
  if (params.IsMap())
    for (const auto& kv : params) names.push_back(kv.first.Scalar());
  for (SearchedParameter& s : t.search) {
    const std::string what = fmt::format("search '{}'", s.name);
    const YAML::Node v = params.IsMap() ? params[s.name] : YAML::Node();
    if (!v.IsDefined()) {
      d.error(s.where, fmt::format("{}: {} has no parameter '{}'{}", what, t.skill, s.name,
                                   did_you_mean(s.name, names)));
      continue;
    }
    const Location at = config::at(t.skill, v);
    const auto current = v.IsScalar() ? written_number(v.Scalar()) : std::nullopt;
    if (!current) {
      d.error(s.where, fmt::format("{}: the skill's value at {}:{}:{} is not a number: it "
                                   "cannot be searched",
                                   what, at.file, at.line, at.column));
      continue;
    }
    if (current->quantity != s.quantity) {
      d.error(s.where,
              fmt::format("{}: the range is {}, the skill's value '{}' {}", what,
                          a_quantity(s.quantity), v.Scalar(), a_quantity(current->quantity)));
      continue;
    }
    s.current = current->si;
    s.current_text = v.Scalar();
    s.current_at = at;
    s.current_offset = static_cast<std::size_t>(v.Mark().pos);
    if (s.current_offset > text->size() ||
        text->compare(s.current_offset, s.current_text.size(), s.current_text) != 0) {
      d.error(s.where, fmt::format("{}: the skill's value at {}:{}:{} is not a plain scalar "
                                   "(best.yaml replaces its text): write it unquoted",
                                   what, at.file, at.line, at.column));
      continue;
    }
    if (s.current < s.low || s.current > s.high) {
      d.error(s.where, fmt::format("{}: the range {}..{} excludes the skill's own value {} "
                                   "({}:{}:{}): the search starts there",
                                   what, s.text(s.low), s.text(s.high), s.current_text, at.file,
                                   at.line, at.column));
      continue;
    }
    for (const auto& [side, value] : {std::pair{"low", s.low}, std::pair{"high", s.high}}) {
      const skill::SkillLoad load = skill::load_skill_text(
          *text, t.skill, {skill::Override{s.name, fmt::format("{:.17g}", value)}});
      if (load.skill) continue;
      std::string first;
      for (const Diagnostic& m : load.diagnostics.all())
        if (m.severity == Severity::kError && first.empty()) first = m.text();
      d.error(s.where,
              fmt::format("{}: the skill refuses {} = {}: {}", what, side, s.text(value), first));
      break;
    }
  }
}

}  // namespace smp::montecarlo
