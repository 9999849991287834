#pragma once
// The scripted D-connector skill wired to the scripted cell: what tests of the cycle, the trace,
// the summary and the figures all start from.
#include <stdexcept>
#include <string>
#include <vector>

#include "smp/control/cycle.h"
#include "smp/skill/loader.h"
#include "support/scripted_cell.h"

namespace smp::test {

inline skill::SkillDefinition load_scripted_skill(
    const std::vector<skill::Override>& overrides = {}) {
  skill::SkillLoad r = skill::load_skill_file(
      std::string(SMP_SOURCE_DIR) + "/tests/skill_files/good/dconnector_scripted.yaml", overrides);
  if (!r.skill) throw std::runtime_error(r.diagnostics.text());
  return std::move(*r.skill);
}

struct ScriptedRun {
  explicit ScriptedRun(const std::vector<skill::Override>& overrides = {},
                       const Wrench& bias = Wrench())
      : definition(load_scripted_skill(overrides)),
        sensing(definition.sensing),
        skill(definition),
        robot(bias),
        cycle(robot, sensing, skill) {}

  skill::SkillDefinition definition;
  skill::SensingChain sensing;
  skill::SkillMachine skill;
  ScriptedRobot robot;
  ControlCycle cycle;
};

}  // namespace smp::test
