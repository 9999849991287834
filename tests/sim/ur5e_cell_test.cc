// The cell with the UR5e arm (robot: ur5e): it starts at the start pose elbow up with the wrist
// bent down, holds still under gravity, follows a commanded tool twist, stops a joint at its
// +-360 deg limit and says so, and seats the DE-9 on a straight insertion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cell_support.h"
#include "smp/geometry/connector_geometry.h"
#include "smp/sim/arm_servo.h"

namespace smp::sim {
namespace {

TEST(Ur5eCell, StartsElbowUpWithTheWristBentDown) {
  const WorldConfig c = test::ur5e_world();
  Cell cell(c);
  ASSERT_NE(cell.arm(), nullptr);
  EXPECT_EQ(cell.arm()->model().name, "UR5e");
  RobotState s;
  cell.read(s);
  const Pose& start = cell.layout().task_T_tool_start;
  EXPECT_LT((s.task_T_tool.position - start.position).norm(), 1e-12);
  EXPECT_LT(s.task_T_tool.orientation.angularDistance(start.orientation), 1e-12);
  const ArmStart& a = cell.arm()->start();
  EXPECT_TRUE(a.ik.within_limits);
  const JointVec deg = a.ik.q * (180.0 / kPi);
  std::printf(
      "[ ur5e start ] q = (%.1f, %.1f, %.1f, %.1f, %.1f, %.1f) deg, manipulability %.4f m^3, "
      "%d Newton steps; Kp = (%.0f ... %.0f) N m/rad\n",
      deg[0], deg[1], deg[2], deg[3], deg[4], deg[5], a.manipulability, a.ik.iterations,
      cell.arm()->kp().maxCoeff(), cell.arm()->kp().minCoeff());
  EXPECT_GT(a.manipulability, 0.05);  // w0 = 0.01 m^3: far from damping
  EXPECT_EQ(cell.arm()->rate().damping, 0.0);
  // Elbow up: the elbow (frame 2's origin, joint 3's axis) above the shoulder (frame 1's) and
  // the wrist (frame 3's); the elbow bent well away from straight (q3 = 0, singular).
  const DhArm::LinkPoses p = cell.arm()->arm().link_poses(a.ik.q);
  EXPECT_GT(p[1].position.z(), p[0].position.z() + 0.1);
  EXPECT_GT(p[1].position.z(), p[2].position.z() + 0.1);
  EXPECT_GT(std::abs(std::sin(a.ik.q[2])), 0.5);
  // The wrist bent down: joint 5 within 10 deg of -90, as far as it gets from its singular 0
  // and 180 deg; the flange's z6 points down.
  EXPECT_NEAR(a.ik.q[4], -kPi / 2, 10 * kPi / 180);
  const Mat3 R = cell.arm()->task_T_base().rotation() * p[5].rotation();
  EXPECT_LT(R.col(2).z(), -0.99);
}

TEST(Ur5eCell, HoldsStillUnderGravity) {
  Cell cell(test::ur5e_world());
  RobotState s0, s;
  cell.read(s0);
  double most = 0.0;  // m
  test::run(cell, 1.0, [&](const RobotState& r, bool&) {
    most = std::max(most, (r.task_T_tool.position - s0.task_T_tool.position).norm());
    return Twist::Zero();
  });
  cell.read(s);
  std::printf("[ ur5e hold ] 1 s at rest: tool moved at most %.2e m, %.2e rad at the end\n", most,
              s.task_T_tool.orientation.angularDistance(s0.task_T_tool.orientation));
  EXPECT_LT(most, 1e-6);
  EXPECT_LT(s.task_T_tool.orientation.angularDistance(s0.task_T_tool.orientation), 1e-5);
  EXPECT_LT(s.twist.vector.norm(), 1e-5);
}

// Gravity on the arm does not reach the sensor: a plug hanging in free space, the tool tilted,
// reads the tool's weight (m g, tool frame, about the tool point) with the ideal sensor, and the
// arm's own gravity torques load the shoulder (joint 1, vertical, none).
TEST(Ur5eCell, TheHangingToolReadsItsWeight) {
  WorldConfig c = test::ur5e_world();
  c.start.position = Vec3(0, 0, 0.05);
  c.start.rotation = Vec3(0.3, -0.2, 0.5);  // rad
  Cell cell(c);
  test::settle(cell, 0.5);
  RobotState s;
  cell.read(s);
  EXPECT_EQ(cell.contacts(), 0);
  const Wrench w = test::weight(cell, s.task_T_tool);
  EXPECT_LT((s.wrench.wrench.force() - w.force()).norm(), 1e-6);
  EXPECT_LT((s.wrench.wrench.torque() - w.torque()).norm(), 1e-5);
  const ArmServo& arm = *cell.arm();
  const Vec3 g_base = arm.task_T_base().orientation.conjugate() * Vec3(0, 0, -9.81);  // m/s^2
  const JointVec tau = arm.arm().gravity_torques(arm.start().ik.q, g_base);
  std::printf(
      "[ ur5e gravity ] the arm's gravity torques at the start: (%.2f, %.2f, %.2f, %.2f, "
      "%.2f, %.2f) N m\n",
      tau[0], tau[1], tau[2], tau[3], tau[4], tau[5]);
  EXPECT_NEAR(tau[0], 0.0, 1e-12);
  EXPECT_GT(std::abs(tau[1]), 10.0);  // N m: the upper arm and forearm reach out
}

// A step of 10 mm/s along the tool's z: the measured velocity's lag and steady-state error.
TEST(Ur5eCell, TracksAToolVelocityStep) {
  Cell cell(test::ur5e_world());
  const double v = 0.01;  // m/s
  std::vector<double> measured, commanded;
  test::run(cell, 0.5, [&](const RobotState& s, bool&) {
    measured.push_back(s.twist.linear().z());
    commanded.push_back(cell.servo().commanded().linear().z());
    return Twist(Vec3(0, 0, v), Vec3::Zero());
  });
  const auto rise =
      std::find_if(measured.begin(), measured.end(), [&](double x) { return x >= 0.9 * v; });
  ASSERT_NE(rise, measured.end());
  const double lag = 1e-3 * static_cast<double>(rise - measured.begin());
  double worst = 0.0;
  for (std::size_t k = 200; k < measured.size(); ++k)
    worst = std::max(worst, std::abs(measured[k] - commanded[k]) / v);
  RobotState s;
  cell.read(s);
  const double off_axis = std::max(s.twist.linear().head<2>().norm(), s.twist.angular().norm());
  std::printf(
      "[ ur5e step ] 10 mm/s along z: 90 %% after %.1f ms; steady-state error %.3f %%; "
      "off-axis %.2e\n",
      lag * 1e3, worst * 100, off_axis);
  EXPECT_LT(lag, 0.02);
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(off_axis, 1e-4);
}

// A move at 40 mm/s along task y, then a zero command (what the fast DE-9 skill does when its
// edge search's contact_lost fires). The set point decelerates at servo.max_linear_acceleration
// a = 10 m/s^2: it goes on v^2 / (2 a) = 0.08 mm, less up to v dt (0.04 mm) for the ramp's steps
// of at most a period dt; the arm's tool stops where its set point does, within its joint
// servos' lag. The ideal cartesian servo's flange, behind its target by the weld's lag, goes on
// further; its overrun is printed beside the arm's (docs/world-files.md: why the fast DE-9
// skill, whose connector_width counted on that overrun, ended short in y on an arm until its edge
// search counted to where the tool comes to rest).
struct Overrun {
  double tool = 0.0;       // m, along y after the stop
  double set_point = 0.0;  // m
};

Overrun overrun_after_a_stop(const WorldConfig& c) {
  Cell cell(c);
  const double v = 0.04;  // m/s
  Overrun at_stop, now;
  int k = 0;
  test::run(cell, 0.6, [&](const RobotState& s, bool&) {
    now = {s.task_T_tool.position.y(), cell.servo().pose().position.y()};
    if (k++ == 300) at_stop = now;
    return k <= 300 ? test::task_velocity(s, Vec3(0, v, 0)) : Twist::Zero();
  });
  return {now.tool - at_stop.tool, now.set_point - at_stop.set_point};
}

TEST(Ur5eCell, AStoppedMoveStopsWithinTheSetPointsDeceleration) {
  WorldConfig arm = test::ur5e_world(), servo;
  servo.start.position = arm.start.position;
  const double v = 0.04, a = arm.servo.max_linear_acceleration;  // m/s, m/s^2
  const double ramp = v * v / (2 * a);                           // m
  const Overrun ur = overrun_after_a_stop(arm), ideal = overrun_after_a_stop(servo);
  std::printf(
      "[ ur5e stop ] 40 mm/s along y, then 0: the UR5e's tool goes on %.3f mm (its set "
      "point %.3f mm; v^2/2a = %.3f mm), the ideal servo's %.3f mm\n",
      ur.tool * 1e3, ur.set_point * 1e3, ramp * 1e3, ideal.tool * 1e3);
  EXPECT_LE(ur.set_point, ramp + 1e-9);
  EXPECT_GE(ur.set_point, ramp - v * test::kCycle);
  EXPECT_NEAR(ur.tool, ur.set_point, 0.015e-3);
  EXPECT_GT(ideal.tool, ur.tool);
}

// Turning about the tool's z turns joint 6 (z6 points down, against the tool's z: q6 falls).
// The datasheet's -360 deg is reached after about 4.7 rad: the resolved rate stops the joint
// there, says so, and the tool stops turning.
TEST(Ur5eCell, WristThreeIsStoppedAtItsLimitAndReported) {
  Cell cell(test::ur5e_world());
  const ArmServo& arm = *cell.arm();
  const double q_min = arm.arm().links()[5].q_min;
  const double q6_start = arm.start().ik.q[5];
  ASSERT_GT(q6_start - q_min, 1.0);  // rad: it has a way to go
  const double w = 1.8;              // rad/s, below the servo's 2 rad/s
  const double seconds = (q6_start - q_min) / w + 0.5;
  test::run(cell, seconds,
            [&](const RobotState&, bool&) { return Twist(Vec3::Zero(), Vec3(0, 0, w)); });
  EXPECT_NE(arm.diagnostics().position_stopped_joints & (1u << 5), 0u);
  EXPECT_GE(arm.q_ref()[5], q_min);
  EXPECT_NEAR(arm.q_ref()[5], q_min, 1e-9);
  RobotState s;
  cell.read(s);
  EXPECT_LT(std::abs(s.twist.angular().z()), 1e-3);
  std::printf("[ ur5e limit ] joint 6 from %.1f deg to %.3f deg (limit %.1f), stopped %lld steps\n",
              q6_start * 180 / kPi, arm.q_ref()[5] * 180 / kPi, q_min * 180 / kPi,
              static_cast<long long>(arm.diagnostics().position_stopped_steps));
}

// The straight insertion of arm_cell_test.cc with the UR5e: down at 5 mm/s with zero pose error
// until the set point is past the full depth by what makes the grasp springs push the plug onto
// the floor with 10 N more than the pins' friction, then hold.
TEST(Ur5eCell, StraightDownWithZeroErrorSeatsTheDe9) {
  WorldConfig c = test::ur5e_world();
  c.start.position = Vec3(0, 0, 0.005);
  Cell cell(c);
  const double face = test::face_z(cell);
  const double pins =
      c.dsub.pin_force_per_contact * geometry::connector_table(geometry::DShell::kE).contacts;
  const double stop_z = face - c.dsub.depth - (pins + 10.0) / c.grasp.linear_stiffness;
  test::run(cell, 3.0, [&](const RobotState& s, bool&) {
    const bool going = cell.servo().pose().position.z() > stop_z;
    return going ? test::task_velocity(s, Vec3(0, 0, -0.005)) : Twist::Zero();
  });
  EXPECT_TRUE(cell.finite());
  EXPECT_EQ(cell.mujoco_warnings(), 0);
  EXPECT_TRUE(cell.seated()) << "depth " << cell.insertion_depth() << " m, tilt " << cell.tilt();
  EXPECT_NEAR(cell.insertion_depth(), c.dsub.depth, c.truth.seated_depth_tolerance);
  EXPECT_LT(cell.tilt(), 0.01);
  EXPECT_GT(cell.contact_force().z(), 0.5);
  std::printf(
      "[ ur5e insertion DE-9 ] depth %.4f mm (full %.1f mm), tilt %.2e rad, floor force "
      "%.2f N, min manipulability %.4f m^3\n",
      cell.insertion_depth() * 1e3, c.dsub.depth * 1e3, cell.tilt(), cell.contact_force().z(),
      cell.arm()->diagnostics().min_manipulability);
}

}  // namespace
}  // namespace smp::sim
