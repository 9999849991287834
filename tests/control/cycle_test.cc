#include "smp/control/cycle.h"

#include <gtest/gtest.h>

#include "smp/control/lockstep.h"
#include "smp/skill/loader.h"
#include "support/alloc_counter.h"
#include "support/scripted_cell.h"

namespace smp {
namespace {

skill::SkillDefinition load_dconnector() {
  skill::SkillLoad r = skill::load_skill_file(std::string(SMP_SOURCE_DIR) +
                                              "/tests/skill_files/good/dconnector_scripted.yaml");
  if (!r.skill) throw std::runtime_error(r.diagnostics.text());
  return std::move(*r.skill);
}

// The whole loop on the robot interface: a biased sensor is tared while the robot holds still,
// then the skill runs to its success state, in lockstep with the (scripted) world.
TEST(ControlCycle, TaresWhileStillThenRunsTheSkillToSuccess) {
  skill::SkillDefinition def = load_dconnector();
  skill::SensingChain sensing(def.sensing);
  skill::SkillMachine skill(std::move(def));
  test::ScriptedRobot robot(Wrench(Vec3(3.0, -2.0, 1.5), Vec3(0.1, 0.0, -0.1)));  // bias
  ControlCycle cycle(robot, sensing, skill);
  double moved_while_settling = 0;
  const Vec3 start = robot.cell.p;
  const LockstepResult r = run_lockstep(cycle, robot, 60.0, [&](const ControlCycle& c) {
    if (c.phase() == CyclePhase::kSettling) moved_while_settling = (robot.cell.p - start).norm();
  });
  EXPECT_TRUE(r.finished);
  EXPECT_TRUE(skill.succeeded());
  EXPECT_EQ(moved_while_settling, 0.0);
  EXPECT_NEAR(cycle.skill_start_time(), 0.2, 1.5e-3);  // the tare window, 0.2 s
  // Untared, the -2 N bias along y would read as contact at once; tared, the skill found the
  // real edge and mated inside the opening.
  EXPECT_TRUE(robot.cell.inside);
}

TEST(ControlCycle, StepAllocatesNothing) {
  skill::SkillDefinition def = load_dconnector();
  skill::SensingChain sensing(def.sensing);
  skill::SkillMachine skill(std::move(def));
  test::ScriptedRobot robot;
  ControlCycle cycle(robot, sensing, skill);
  test::AllocationScope scope;
  for (int k = 0; k < 20000 && cycle.phase() != CyclePhase::kFinished; ++k) {
    cycle.step();
    robot.advance(1e-3);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(cycle.phase(), CyclePhase::kFinished);
}

}  // namespace
}  // namespace smp
