#include "smp/skill/overrides.h"

namespace smp::skill {

bool names_world_field(std::string_view name) noexcept {
  return name.find('.') != std::string_view::npos;
}

SplitOverrides split_overrides(const std::vector<Override>& overrides) {
  SplitOverrides split;
  for (const Override& o : overrides)
    (names_world_field(o.name) ? split.world : split.skill).push_back(o);
  return split;
}

std::optional<std::vector<Override>> parse_overrides(const std::vector<std::string>& texts,
                                                     std::string* bad) {
  std::vector<Override> parsed;
  for (const std::string& text : texts) {
    std::optional<Override> o = parse_override(text);
    if (!o) {
      if (bad != nullptr) *bad = text;
      return std::nullopt;
    }
    parsed.push_back(std::move(*o));
  }
  return parsed;
}

}  // namespace smp::skill
