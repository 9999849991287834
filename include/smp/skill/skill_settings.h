#pragma once
// A skill file's `settings:` section: SkillDefinition's control period, transitions per cycle
// and bumpless time, described by a field table and read by the one field reader.
#include <yaml-cpp/yaml.h>

#include <array>

#include "smp/config/value_reader.h"
#include "smp/config/params.h"
#include "smp/skill/definition.h"

namespace smp::skill {

// control_period (s, (0, 0.1]), max_transitions_per_cycle ([1, 16]), bumpless_time (s, [0, 10]),
// insertion (true or false).
const std::array<ParamSpec<SkillDefinition>, 4>& skill_settings_fields();

// Reads the `settings:` mapping n into def; every problem a diagnostic at its node, named as
// "settings: 'control_period'". Values may be `$name` skill parameters.
void read_skill_settings(config::ValueReader& r, const YAML::Node& n, SkillDefinition& def);

}  // namespace smp::skill
