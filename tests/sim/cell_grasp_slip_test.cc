// Issue 4: the grasp slips when the lateral force passes its limit, and not before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "cell_support.h"
#include "smp/sim/cell_run.h"
#include "smp/skill/loader.h"

namespace smp::sim {
namespace {

struct Push {
  double most_force = 0.0;         // N, largest lateral contact force seen
  double force_before_slip = 0.0;  // N, largest lateral force while the hold had not slid
  double slip = 0.0;               // m, how far the slides' hold slid, at the end
  double turn = 0.0;               // rad, how far the hinges' hold slid, at the end
};

// Pushes the plug (-y) against the wide wall's outer face with a force loop whose target rises
// at 15 N/s to `target`, then holds it for a second.
Push push(WorldConfig c, double target) {
  c.start.position = Vec3(0, 0.0101, -0.003);
  Cell cell(c);
  Push p;
  double t = 0.0;
  test::run(cell, target / 15.0 + 1.0, [&](const RobotState& s, bool&) {
    const double lateral = std::abs(cell.contact_force().y());
    p.most_force = std::max(p.most_force, lateral);
    if (cell.grasp_slip().norm() == 0.0)
      p.force_before_slip = std::max(p.force_before_slip, lateral);
    const double goal = std::min(target, 15.0 * t);
    t += test::kCycle;
    const double speed = std::clamp(2e-3 * (goal - lateral), -0.005, 0.005);
    return test::task_velocity(s, Vec3(0, -speed, 0));
  });
  p.slip = cell.grasp_slip().head<3>().norm();
  p.turn = cell.grasp_slip().tail<3>().norm();
  return p;
}

TEST(GraspSlip, HoldsBelowTheLimit) {
  WorldConfig c;
  const Push p = push(c, 0.9 * c.grasp.slip_force);
  EXPECT_GT(p.most_force, 0.85 * c.grasp.slip_force);
  EXPECT_EQ(p.slip, 0.0);
  EXPECT_EQ(p.turn, 0.0);
}

TEST(GraspSlip, SlipsPastTheLimitAndCapsTheForce) {
  WorldConfig c;
  const Push p = push(c, 1.5 * c.grasp.slip_force);
  // Not before: the hold stood until the force reached its limit...
  EXPECT_GT(p.force_before_slip, 0.98 * c.grasp.slip_force);
  // ...then the part slid in the jaws and the force could not rise past it.
  EXPECT_LT(p.most_force, 1.02 * c.grasp.slip_force);
  EXPECT_GT(p.slip, 1e-3);
  std::printf("[ slip ] limit %.1f N: held up to %.2f N, most %.2f N, slid %.2f mm\n",
              c.grasp.slip_force, p.force_before_slip, p.most_force, p.slip * 1e3);
}

TEST(GraspSlip, RigidGraspNeverSlips) {
  WorldConfig c;
  c.grasp.kind = GraspKind::kRigid;
  const Push p = push(c, 1.5 * c.grasp.slip_force);
  EXPECT_GT(p.most_force, 1.45 * c.grasp.slip_force);
  EXPECT_EQ(p.slip, 0.0);
}

TEST(GraspSlip, TorqueLimitLetsThePartTurn) {
  // A hold weaker in torque than in force: pushing the tip sideways, about 13 mm below the
  // jaws, turns the part in the jaws long before the slides would give.
  WorldConfig c;
  c.grasp.slip_torque = 0.1;  // N m
  const Push p = push(c, 20.0);
  EXPECT_GT(p.turn, 0.01);
  EXPECT_EQ(p.slip, 0.0) << "the slides held";
  EXPECT_LT(p.most_force, 0.5 * c.grasp.slip_force);
}

// Issue 13: a part heavier than the hold slides out of the jaws under its own weight; the run
// ends there, a failure that says so, with the time in the summary (not a plain timeout).
TEST(GraspSlip, APartTooHeavyForTheHoldLeavesTheGripperAndEndsTheRun) {
  skill::SkillLoad skill =
      skill::load_skill_file(std::string(SMP_SOURCE_DIR) + "/skills/dconnector_9pin.yaml");
  ASSERT_TRUE(skill.skill) << skill.diagnostics.text();
  WorldConfig c;
  c.start.position = Vec3(0, -0.012, 0.01);  // in free space above the table
  c.part.mass = 10.0;                        // kg: 98 N against the 30 N hold
  CellRun heavy(*skill.skill, c);
  const RunSummary s = heavy.run(5.0);
  EXPECT_EQ(s.result, "failure");
  ASSERT_TRUE(s.part_left_gripper_s.has_value());
  EXPECT_NE(s.reason.find("the part left the gripper"), std::string::npos) << s.reason;
  EXPECT_LT(s.sim_time_s, 1.0);  // it slid 7.5 mm within the tare, long before any time limit
  EXPECT_TRUE(heavy.cell().part_left_gripper());

  c.part.mass = 0.03;  // the DE-9's plug: held
  CellRun light(*skill.skill, c);
  const RunSummary ok = light.run(1.0);
  EXPECT_FALSE(ok.part_left_gripper_s.has_value());
  EXPECT_FALSE(light.cell().part_left_gripper());
}

}  // namespace
}  // namespace smp::sim
