#include "smp/skill/loader.h"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sections.h"
#include "smp/config/value_reader.h"
#include "smp/config/yaml_text.h"

namespace smp {

std::optional<Override> parse_override(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) return std::nullopt;
  return Override{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

LoadResult load_skill_text(std::string_view text, const std::string& file,
                           const std::vector<Override>& overrides) {
  LoadResult result;
  try {
    const auto root = config::parse_yaml(text, file, result.diagnostics);
    if (!root) return result;
    config::SkillReader reader(file, result.diagnostics);
    result.skill = reader.read(*root, overrides);
    if (result.diagnostics.has_errors()) result.skill.reset();
  } catch (const std::exception& e) {
    // A loader bug, not a file problem: still a message, never a crash.
    result.diagnostics.error({file, 0, 0}, std::string("internal error while loading: ") + e.what());
    result.skill.reset();
  }
  return result;
}

LoadResult load_skill_file(const std::string& path, const std::vector<Override>& overrides) {
  LoadResult r;
  const auto text = config::read_config_file(path, r.diagnostics);
  return text ? load_skill_text(*text, path, overrides) : r;
}

}  // namespace smp
