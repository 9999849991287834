#pragma once
// --set overrides as `smp run`, `smp replay`, `smp validate` and a sweep's trials take them:
// "name=value" (value in YAML syntax); a dotted name (`start.position_error.x`) is a world
// field, any other (`goal_threshold`) a skill parameter. The one place that rule is written.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "smp/skill/loader.h"

namespace smp::skill {

// The overrides of one run, routed to the file each applies to, each list in the given order.
struct SplitOverrides {
  std::vector<Override> skill;  // skill parameters
  std::vector<Override> world;  // world fields, by their dotted name
};

bool names_world_field(std::string_view name) noexcept;  // the name has a dot
SplitOverrides split_overrides(const std::vector<Override>& overrides);

// Parses every "name=value"; nothing when one has no '=' (then *bad, if given, is that text).
std::optional<std::vector<Override>> parse_overrides(const std::vector<std::string>& texts,
                                                     std::string* bad = nullptr);

}  // namespace smp::skill
