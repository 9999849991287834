#include "smp/skill/loader.h"

#include <fmt/format.h>

#include "passes.h"
#include "smp/skill/skill_settings.h"
#include "smp/config/value_reader.h"
#include "smp/config/yaml_text.h"

namespace smp::skill {

std::optional<Override> parse_override(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) return std::nullopt;
  return Override{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

namespace {

constexpr std::size_t kMaxInstances = 64;

// The passes (see passes.h), each on what the one before left; nothing when an error stops them.
std::optional<SkillDefinition> read_skill(const YAML::Node& root, skill::SkillFileContext& c,
                                          const std::vector<Override>& overrides) {
  auto schema = skill::parse_skill_file(root, c);
  if (!schema) return std::nullopt;
  skill::desugar(*schema);
  SkillDefinition def;
  def.file = c.file;
  def.name = schema->name;
  def.description = schema->description;
  if (schema->settings) skill::read_skill_settings(c.values, *schema->settings, def);
  skill::read_skill_parameters(schema->parameters, overrides, c);
  skill::ParamPlaces places;
  skill::read_instances(*schema, c, def, places);
  skill::resolve_states(*schema, c, def);
  skill::resolve_bindings(*schema, c, def);
  for (const auto& [name, p] : c.values.parameters()) {
    if (!p.used)
      c.diagnostics.warning(p.origin, fmt::format("skill parameter '{}' is never used", name));
  }
  if (def.instances.size() > kMaxInstances) {
    c.diagnostics.error({c.file, 0, 0},
                        fmt::format("{} primitive instances (with timeouts and distances); "
                                    "a skill may have at most {}",
                                    def.instances.size(), kMaxInstances));
  }
  if (c.diagnostics.has_errors()) return std::nullopt;
  skill::check_graph(def, c.diagnostics);
  if (c.diagnostics.has_errors()) return std::nullopt;
  skill::trial_build(def, places, c.diagnostics);
  if (c.diagnostics.has_errors()) return std::nullopt;
  return def;
}

}  // namespace

SkillLoad load_skill_text(std::string_view text, const std::string& file,
                           const std::vector<Override>& overrides) {
  SkillLoad result;
  try {
    const auto root = config::parse_yaml(text, file, result.diagnostics);
    if (!root) return result;
    skill::SkillFileContext context(file, result.diagnostics);
    result.skill = read_skill(*root, context, overrides);
    if (result.diagnostics.has_errors()) result.skill.reset();
  } catch (const std::exception& e) {
    // A loader bug, not a file problem: still a message, never a crash.
    result.diagnostics.error({file, 0, 0}, std::string("internal error while loading: ") + e.what());
    result.skill.reset();
  }
  return result;
}

SkillLoad load_skill_file(const std::string& path, const std::vector<Override>& overrides,
                          files::FileSnapshot* snapshot) {
  SkillLoad r;
  const auto text = config::read_config_file(path, r.diagnostics, "a skill file", snapshot);
  return text ? load_skill_text(*text, path, overrides) : r;
}

}  // namespace smp::skill
