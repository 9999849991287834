// The PUMA 560 cell under the supervisor: what the arm reports of its joints (RobotState::joints)
// against its own kinematics, and the supervisor stopping the arm, not letting it pass, at a
// joint's position limit and near a singular pose, with the resolved rate's damping read from
// the world file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cell_support.h"
#include "smp/control/supervisor.h"
#include "smp/sim/arm_servo.h"

// A named namespace of its own, so that CI's unity build may batch it with the other arm tests
// whatever their file-local helpers are called.
namespace smp::sim::arm_supervisor_test {
namespace {

JointVec joints(const JointStatus& j) {
  JointVec q;
  for (int i = 0; i < kArmJoints; ++i) q[i] = j.q[static_cast<std::size_t>(i)];
  return q;
}

// What a supervised run saw: the fault, and joint 5 and the manipulability over the run.
struct Supervised {
  FaultRecord fault;
  double q5_min = 1e9, q5_max = -1e9;  // rad, measured, over the whole run (after the fault too)
  double min_manipulability = 1e9;     // m^3, as reported
  double max_damping = 0.0;            // m, as reported
  double max_speed_ratio = 0.0;        // the largest |qd_i| / qd_max_i measured
};

// The cell under a Supervisor with the world's limits: each cycle read, sense (the wrench the
// environment applies as the conditioned one), command v_tool (tool frame), write, advance; for
// `seconds`, going on after a fault (the supervisor then commands zero) so that the arm's coming
// to rest is seen.
Supervised run_supervised(Cell& cell, double seconds, const Twist& v_tool) {
  Supervisor sup(cell.config().supervisor, test::kCycle);
  Supervised out;
  std::int64_t k = 0;
  test::run(cell, seconds, [&](const RobotState& s, bool&) {
    sup.sense(s, test::environment(cell, s), k++);
    const JointStatus& j = s.joints;
    out.q5_min = std::min(out.q5_min, j.q[4]);
    out.q5_max = std::max(out.q5_max, j.q[4]);
    out.min_manipulability = std::min(out.min_manipulability, j.manipulability);
    out.max_damping = std::max(out.max_damping, j.damping);
    for (int i = 0; i < j.count; ++i)
      out.max_speed_ratio = std::max(out.max_speed_ratio, std::abs(j.qd[i]) / j.qd_max[i]);
    return sup.command(v_tool);
  });
  out.fault = sup.fault();
  return out;
}

TEST(ArmSupervisor, TheArmReportsItsJointsAndTheServoNone) {
  WorldConfig c = test::arm_world();
  c.arm.singular_manipulability = 0.2;  // m^3: above the start's 0.098, so the rate damps there
  c.arm.max_damping = 0.05;             // m
  Cell cell(c);
  const ArmServo& arm = *cell.arm();
  RobotState s;
  test::run(cell, 0.05,
            [](const RobotState&, bool&) { return Twist(Vec3(0.01, 0, 0), Vec3::Zero()); });
  cell.read(s);
  const JointStatus& j = s.joints;
  ASSERT_EQ(j.count, 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(j.q_min[i], arm.arm().links()[i].q_min);
    EXPECT_EQ(j.q_max[i], arm.arm().links()[i].q_max);
    EXPECT_EQ(j.qd_max[i], arm.arm().links()[i].qd_max);
  }
  // The manipulability of the joints reported, and the pose is their forward kinematics.
  const JointVec q = joints(j);
  EXPECT_NEAR(j.manipulability, manipulability(arm.arm().jacobian_tool(q, arm.wrist_T_tool())),
              1e-15);
  const Pose fk = arm.task_T_base() * arm.arm().flange_pose(q) * arm.wrist_T_tool();
  EXPECT_LT((fk.position - s.task_T_tool.position).norm(), 1e-15);
  // The damping follows the schedule lambda^2 = (1 - (w / w0)^2) lambda_max^2 of the world's w0
  // and lambda_max, at the joint reference the last step used.
  const double w = arm.rate().manipulability;
  ASSERT_LT(w, 0.2);
  EXPECT_NEAR(j.damping, 0.05 * std::sqrt(1.0 - (w / 0.2) * (w / 0.2)), 1e-12);
  EXPECT_GT(j.damping, 0.0);

  Cell servo{WorldConfig{}};
  servo.read(s);
  EXPECT_EQ(s.joints.count, 0);
}

// Turning about the tool's y bends the wrist (joint 5, from -50 deg toward its -100 deg limit).
// The resolved rate brakes the joint onto the limit; the supervisor faults on it, and the arm
// comes to rest there. The measured joint passes the limit by no more than the PD servo's lag
// behind a reference decelerating at a, a / w^2 (0.023 deg at 10 rad/s^2 and 25 Hz): an instant
// stop at 1 rad/s, without the braking, overshot by 0.2 deg.
TEST(ArmSupervisor, AJointAtItsPositionLimitIsAFaultAndIsNotPassed) {
  const WorldConfig c = test::arm_world();
  Cell cell(c);
  const double q_min = cell.arm()->arm().links()[4].q_min;
  const double w = 2 * kPi * c.arm.joint_bandwidth;       // rad/s
  const double lag = c.arm.limit_deceleration / (w * w);  // rad
  const Supervised r = run_supervised(cell, 1.5, Twist(Vec3::Zero(), Vec3(0, 1.0, 0)));
  std::printf(
      "[ arm limit fault ] %s on %s at %.3f s: %.4f deg (limit %.1f); lowest %.4f deg (the "
      "servo's lag a / w^2: %.4f deg)\n",
      fault_name(r.fault.kind), channel_name(r.fault.channel), r.fault.t, r.fault.value * 180 / kPi,
      r.fault.limit * 180 / kPi, r.q5_min * 180 / kPi, lag * 180 / kPi);
  EXPECT_EQ(r.fault.kind, FaultKind::kJointPositionLimit);
  EXPECT_EQ(r.fault.channel, FaultChannel::kJointQ5);
  EXPECT_EQ(r.fault.limit, q_min);
  EXPECT_GE(r.fault.value, q_min - lag);  // measured: at the limit or just past it
  EXPECT_LT(r.fault.value, q_min + 2 * kPi / 180);
  EXPECT_GE(r.q5_min, q_min - 1.1 * lag);
  EXPECT_LT(r.max_speed_ratio, 1.0);
}

// Turning the other way straightens the wrist toward joint 5 at 0, where joints 4 and 6 line up
// and the arm is singular. The resolved rate damps from w0, the supervisor faults below
// min_manipulability, and the arm stops short of the singular pose.
TEST(ArmSupervisor, ANearlySingularPoseIsAFaultBeforeTheSingularity) {
  const WorldConfig c = test::arm_world();
  Cell cell(c);
  const Supervised r = run_supervised(cell, 1.5, Twist(Vec3::Zero(), Vec3(0, -1.0, 0)));
  std::printf(
      "[ arm singular fault ] %s at %.3f s: manipulability %.5f m^3 (limit %.4f); joint 5 "
      "%.3f deg at the fault, nearest 0 over the run %.3f deg; damping up to %.4f m\n",
      fault_name(r.fault.kind), r.fault.t, r.fault.value, r.fault.limit,
      r.fault.state.joints.q[4] * 180 / kPi, r.q5_max * 180 / kPi, r.max_damping);
  EXPECT_EQ(r.fault.kind, FaultKind::kSingularPose);
  EXPECT_EQ(r.fault.channel, FaultChannel::kManipulability);
  EXPECT_LT(r.fault.value, c.supervisor.min_manipulability);
  EXPECT_GT(r.fault.value, 0.0);
  EXPECT_GT(r.max_damping, 0.0);  // damped below w0 = 0.01 m^3, before the fault
  EXPECT_LT(r.q5_max, 0.0);       // joint 5 never reached 0: the arm stopped short of it
  EXPECT_LT(r.fault.state.joints.q[4], 0.0);
  EXPECT_LT(r.max_speed_ratio, 1.0);
}

}  // namespace
}  // namespace smp::sim::arm_supervisor_test
