// The cell with the PUMA 560 arm (robot: puma560): what read() reports against MuJoCo's own
// state, holding still under gravity, tracking a commanded tool twist (a step and sines: the lag
// and the -3 dB bandwidth are printed), a joint stopped at its limit, a straight insertion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "cell_support.h"
#include "smp/geometry/connector_geometry.h"
#include "smp/sim/arm_servo.h"

namespace smp::sim {
namespace {

TEST(ArmCell, StartsAtTheStartPoseInAWellConditionedPose) {
  const WorldConfig c = test::arm_world();
  Cell cell(c);
  ASSERT_NE(cell.arm(), nullptr);
  RobotState s;
  cell.read(s);
  const Pose& start = cell.layout().task_T_tool_start;
  EXPECT_LT((s.task_T_tool.position - start.position).norm(), 1e-12);
  EXPECT_LT(s.task_T_tool.orientation.angularDistance(start.orientation), 1e-12);
  const ArmStart& a = cell.arm()->start();
  const JointVec deg = a.ik.q * (180.0 / kPi);
  std::printf(
      "[ arm start ] q = (%.1f, %.1f, %.1f, %.1f, %.1f, %.1f) deg, manipulability %.4f "
      "m^3, %d Newton steps; Kp = (%.0f ... %.0f) N m/rad\n",
      deg[0], deg[1], deg[2], deg[3], deg[4], deg[5], a.manipulability, a.ik.iterations,
      cell.arm()->kp().maxCoeff(), cell.arm()->kp().minCoeff());
  EXPECT_GT(a.manipulability, 0.05);  // w0 = 0.01 m^3: far from damping
  EXPECT_EQ(cell.arm()->rate().damping, 0.0);
  // Joint 5 (the wrist's bend) at least 30 deg from 0, its singular angle, and from its limits.
  EXPECT_GT(std::abs(a.ik.q[4]), 30 * kPi / 180);
  EXPECT_LT(std::abs(a.ik.q[4]), 70 * kPi / 180);
}

// read() gives the tool pose by forward kinematics of the measured joints; with a rigid grasp
// the plug's tip site (MuJoCo's own kinematics of its body tree) is the tool point.
TEST(ArmCell, ReadsTheToolPoseMuJoCoHas) {
  WorldConfig c = test::arm_world();
  c.grasp.kind = GraspKind::kRigid;
  Cell cell(c);
  double worst_position = 0.0, worst_angle = 0.0;
  double worst_v = 0.0, worst_w = 0.0, fastest = 0.0;  // m/s, rad/s
  std::vector<RobotState> states;
  int k = 0;
  test::run(cell, 0.4, [&](const RobotState& s, bool&) {
    const Pose truth = cell.part_pose();
    worst_position = std::max(worst_position, (s.task_T_tool.position - truth.position).norm());
    worst_angle =
        std::max(worst_angle, s.task_T_tool.orientation.angularDistance(truth.orientation));
    // The twist read at the cycle before, against the central difference of the poses around it
    // (tool frame of that cycle), once the commanded twist has slewed to its smooth path.
    states.push_back(s);
    if (states.size() >= 50) {
      const RobotState& a = states[states.size() - 3];
      const RobotState& b = states[states.size() - 2];
      const Mat3 R = b.task_T_tool.rotation();
      const Vec3 v = R.transpose() * (s.task_T_tool.position - a.task_T_tool.position) / 2e-3;
      const Eigen::AngleAxisd turn(a.task_T_tool.orientation.conjugate() *
                                   s.task_T_tool.orientation);
      const Vec3 w = turn.angle() * turn.axis() / 2e-3;
      worst_v = std::max(worst_v, (b.twist.linear() - v).norm());
      worst_w = std::max(worst_w, (b.twist.angular() - w).norm());
      fastest = std::max(fastest, b.twist.linear().norm());
    }
    const double t = 1e-3 * k++;
    return Twist(Vec3(0.02 * std::sin(9 * t), 0.015, -0.01),
                 Vec3(0.1, -0.2 * std::cos(7 * t), 0.3));
  });
  RobotState s;
  cell.read(s);
  EXPECT_GT((s.task_T_tool.position - cell.layout().task_T_tool_start.position).norm(), 5e-3);
  std::printf(
      "[ arm read ] FK vs MuJoCo tool point: %.2e m, %.2e rad; J qd vs the poses' central "
      "difference: %.2e m/s, %.2e rad/s (up to %.3f m/s)\n",
      worst_position, worst_angle, worst_v, worst_w, fastest);
  EXPECT_LT(worst_v, 1e-4);
  EXPECT_LT(worst_w, 1e-3);
  EXPECT_LT(worst_position, 1e-9);
  EXPECT_LT(worst_angle, 1e-9);
}

TEST(ArmCell, HoldsStillUnderGravity) {
  Cell cell(test::arm_world());
  RobotState s0, s;
  cell.read(s0);
  double most = 0.0;  // m
  test::run(cell, 1.0, [&](const RobotState& r, bool&) {
    most = std::max(most, (r.task_T_tool.position - s0.task_T_tool.position).norm());
    return Twist::Zero();
  });
  cell.read(s);
  std::printf("[ arm hold ] 1 s at rest: tool moved at most %.2e m, %.2e rad at the end\n", most,
              s.task_T_tool.orientation.angularDistance(s0.task_T_tool.orientation));
  // Without the bias forces' feed-forward the shoulder alone would sag its gravity torque over
  // Kp: about 0.5 mm at the tool.
  EXPECT_LT(most, 1e-6);
  EXPECT_LT(s.task_T_tool.orientation.angularDistance(s0.task_T_tool.orientation), 1e-5);
  EXPECT_LT(s.twist.vector.norm(), 1e-5);
}

// A step of 10 mm/s along the tool's z: the measured velocity's lag behind the commanded one
// and its steady-state error.
TEST(ArmCell, TracksAToolVelocityStep) {
  Cell cell(test::arm_world());
  const double v = 0.01;  // m/s
  std::vector<double> measured, commanded;
  test::run(cell, 0.5, [&](const RobotState& s, bool&) {
    measured.push_back(s.twist.linear().z());
    commanded.push_back(cell.servo().commanded().linear().z());
    return Twist(Vec3(0, 0, v), Vec3::Zero());
  });
  // ms after the write until the measured velocity reached 90 % of the step.
  const auto rise =
      std::find_if(measured.begin(), measured.end(), [&](double x) { return x >= 0.9 * v; });
  ASSERT_NE(rise, measured.end());
  const double lag = 1e-3 * static_cast<double>(rise - measured.begin());
  double worst = 0.0, off_axis = 0.0;  // over the last 0.3 s
  RobotState s;
  cell.read(s);
  for (std::size_t k = 200; k < measured.size(); ++k)
    worst = std::max(worst, std::abs(measured[k] - commanded[k]) / v);
  off_axis = std::max(s.twist.linear().head<2>().norm(), s.twist.angular().norm());
  const double position_lag = (cell.servo().pose().position - s.task_T_tool.position).norm();  // m
  std::printf(
      "[ arm step ] 10 mm/s along z: 90 %% after %.1f ms; steady-state error %.3f %%; "
      "off-axis %.2e; set point ahead by %.2e m\n",
      lag * 1e3, worst * 100, off_axis, position_lag);
  EXPECT_LT(lag, 0.02);
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(off_axis, 1e-4);
  EXPECT_LT(position_lag, 1e-4);
}

// Sines of the tool's z velocity, 2 mm/s, from 1 Hz up: the gain (measured over commanded, by
// their first Fourier coefficients over whole periods) and the frequency where it falls to
// -3 dB, against one joint's closed form. A joint servo with velocity feed-forward,
// M qdd = Kd (qd_ref - qd) + Kp (q_ref - q), passes qd_ref to qd by
//   H(s) = (2 zeta w s + w^2) / (s^2 + 2 zeta w s + w^2),
// which rises above 1 before it falls (1.15 at 20 Hz for w = 2 pi 25 Hz, zeta = 1) and is at
// -3 dB where (w_3dB / w)^2 = 3 + sqrt(10) for zeta = 1: 62 Hz. The arm's joints are coupled and
// the tool's z moves three of them; the closed form is what it should be near.
double one_joint_gain(double f, double bandwidth, double zeta) {
  const std::complex<double> s(0.0, 2 * kPi * f);
  const double w = 2 * kPi * bandwidth;
  return std::abs((2 * zeta * w * s + w * w) / (s * s + 2 * zeta * w * s + w * w));
}

TEST(ArmCell, TracksSinesUpToItsBandwidth) {
  const double amplitude = 0.002;                                                       // m/s
  const std::vector<double> frequencies{1, 5, 10, 20, 40, 60, 80, 100, 150, 200, 300};  // Hz
  const ArmConfig arm;
  std::vector<double> gains, phases;
  for (const double f : frequencies) {
    Cell cell(test::arm_world());
    const int periods = f < 5 ? 2 : 5;
    const double settle = 0.05;  // s before measuring
    const double length = settle + periods / f;
    std::complex<double> in = 0.0, out = 0.0;
    int k = 0;
    test::run(cell, length, [&](const RobotState& s, bool&) {
      const double t = 1e-3 * k++;
      if (t >= settle + 1e-9) {
        // Both are of the state at t: the commanded twist the last step used, and the measured.
        const std::complex<double> e = std::exp(std::complex<double>(0, -2 * kPi * f * t));
        in += cell.servo().commanded().linear().z() * e;
        out += s.twist.linear().z() * e;
      }
      return Twist(Vec3(0, 0, amplitude * std::sin(2 * kPi * f * t)), Vec3::Zero());
    });
    gains.push_back(std::abs(out / in));
    phases.push_back(std::arg(out / in) * 180 / kPi);
  }
  double bandwidth = 0.0;  // Hz, log-interpolated where the gain crosses 1/sqrt(2)
  for (std::size_t i = 1; i < frequencies.size() && bandwidth == 0.0; ++i) {
    const double g0 = gains[i - 1], g1 = gains[i], cut = 1.0 / std::sqrt(2.0);
    if (g0 >= cut && g1 < cut) {
      const double x = (g0 - cut) / (g0 - g1);
      bandwidth = std::exp(std::log(frequencies[i - 1]) +
                           x * (std::log(frequencies[i]) - std::log(frequencies[i - 1])));
    }
  }
  const double zeta = arm.joint_damping_ratio;
  const double closed_form = arm.joint_bandwidth * std::sqrt(3.0 + std::sqrt(10.0));  // zeta 1
  std::printf("[ arm sine ] gain (one joint's closed form; phase deg):");
  for (std::size_t i = 0; i < frequencies.size(); ++i) {
    std::printf(" %g Hz %.3f (%.3f; %.0f)", frequencies[i], gains[i],
                one_joint_gain(frequencies[i], arm.joint_bandwidth, zeta), phases[i]);
  }
  std::printf("; -3 dB at %.0f Hz (closed form %.0f Hz)\n", bandwidth, closed_form);
  ASSERT_EQ(zeta, 1.0);  // the closed form's -3 dB above
  for (std::size_t i = 0; i < frequencies.size() && frequencies[i] <= 20; ++i) {
    EXPECT_NEAR(gains[i], one_joint_gain(frequencies[i], arm.joint_bandwidth, zeta), 0.05)
        << frequencies[i] << " Hz";
  }
  EXPECT_GT(bandwidth, 0.7 * closed_form);
  EXPECT_LT(bandwidth, 1.1 * closed_form);
}

// halt() (the real-time runner's watchdog): the reference becomes zero, the set point
// decelerates within its limits and the joints follow it to rest, whatever is written after.
TEST(ArmCell, AHaltedArmComesToRest) {
  Cell cell(test::arm_world());
  test::run(cell, 0.1,
            [](const RobotState&, bool&) { return Twist(Vec3(0.02, 0, 0), Vec3::Zero()); });
  RobotState s;
  cell.read(s);
  EXPECT_NEAR(s.twist.linear().x(), 0.02, 2e-4);
  cell.halt();
  test::run(cell, 0.1,
            [](const RobotState&, bool&) { return Twist(Vec3(0.02, 0, 0), Vec3::Zero()); });
  cell.read(s);
  EXPECT_LT(s.twist.vector.norm(), 1e-5);
  EXPECT_LT(cell.arm()->qd_ref().norm(), 1e-12);
}

// Rotating about the tool's y bends the wrist (joint 5, from -50 deg toward its -100 deg
// limit): the resolved rate stops it at the limit, says so, and the tool stops turning.
TEST(ArmCell, AJointIsStoppedAtItsPositionLimitAndReported) {
  Cell cell(test::arm_world());
  const ArmServo& arm = *cell.arm();
  const double q_min = arm.arm().links()[4].q_min;
  test::run(cell, 1.0, [&](const RobotState&, bool&) {
    return Twist(Vec3::Zero(), Vec3(0, 1.0, 0));  // rad/s
  });
  EXPECT_NE(arm.diagnostics().position_stopped_joints & (1u << 4), 0u);
  EXPECT_GT(arm.diagnostics().position_stopped_steps, 0);
  EXPECT_GE(arm.q_ref()[4], q_min);
  EXPECT_NEAR(arm.q_ref()[4], q_min, 1e-9);
  RobotState s;
  cell.read(s);
  std::printf("[ arm limit ] joint 5 at %.3f deg (limit %.1f), stopped %lld steps\n",
              arm.q_ref()[4] * 180 / kPi, q_min * 180 / kPi,
              static_cast<long long>(arm.diagnostics().position_stopped_steps));
}

// The straight insertion of cell_insertion_test.cc, with the arm: down at 5 mm/s with zero pose
// error until the set point is past the full depth by what makes the grasp springs push the
// plug onto the floor with 10 N more than the pins' friction, then hold.
TEST(ArmCell, StraightDownWithZeroErrorSeatsTheDe9) {
  WorldConfig c = test::arm_world();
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
      "[ arm insertion DE-9 ] depth %.4f mm (full %.1f mm), tilt %.2e rad, floor force "
      "%.2f N, min manipulability %.4f m^3\n",
      cell.insertion_depth() * 1e3, c.dsub.depth * 1e3, cell.tilt(), cell.contact_force().z(),
      cell.arm()->diagnostics().min_manipulability);
}

}  // namespace
}  // namespace smp::sim
