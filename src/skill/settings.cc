// The `settings:` section (control period, transitions per cycle, bumpless time) into the
// definition. Moved as it was from the old SkillReader::read_settings.
#include <fmt/format.h>

#include "passes.h"

namespace smp::config {

void read_settings(const YAML::Node& n, SkillFileContext& c, SkillDefinition& def) {
  ValueReader& values_ = c.values;
  const auto entries = values_.mapping(n, "settings");
  if (!entries) return;
  values_.unknown_keys(*entries, {"control_period", "max_transitions_per_cycle", "bumpless_time"},
                       "settings");
  for (const MapEntry& e : *entries) {
    if (e.key == "control_period") {
      const auto v = values_.quantity(e.value, Quantity::kTime, "settings: 'control_period'");
      if (v && !(*v > 0 && *v <= 0.1)) {
        values_.error(
            e.value,
            fmt::format("settings: 'control_period' = {:g} s is out of range (0, 0.1] s", *v));
      } else if (v) {
        def.control_period = *v;
      }
    } else if (e.key == "max_transitions_per_cycle") {
      const auto v = values_.integer(e.value, "settings: 'max_transitions_per_cycle'");
      if (v && (*v < 1 || *v > 16)) {
        values_.error(
            e.value,
            fmt::format("settings: 'max_transitions_per_cycle' = {} is out of range [1, 16]", *v));
      } else if (v) {
        def.max_transitions_per_cycle = *v;
      }
    } else if (e.key == "bumpless_time") {
      const auto v = values_.quantity(e.value, Quantity::kTime, "settings: 'bumpless_time'");
      if (v && !(*v >= 0 && *v <= 10)) {
        values_.error(
            e.value,
            fmt::format("settings: 'bumpless_time' = {:g} s is out of range [0, 10] s", *v));
      } else if (v) {
        def.bumpless_time = *v;
      }
    }
  }
}

}  // namespace smp::config
