#include "smp/primitives/orientation_hold.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/signals.h"

namespace smp {
namespace {

// Rotation angle of the tool about a task axis since `held` (rad, small angles).
double angle_about(const Signals& s, const Quat& held, const Vec3& axis) {
  const Eigen::AngleAxisd e(s.task_T_tool.orientation * held.conjugate());
  return e.angle() * e.axis().dot(axis);
}

// Tilted 2 deg about task x after activation, the tool returns as exp(-t / time_constant) on a
// perfect velocity servo (Euler steps of 1 ms: the discrete decay (1 - dt/T)^k).
TEST(OrientationHold, ReturnsToTheHeldOrientationWithItsTimeConstant) {
  OrientationHold hold({.axes = Vec3(1, 1, 0), .time_constant = 0.2, .frame = Frame::kTask});
  Signals s;
  s.task_T_tool.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));  // any start
  hold.reset(s);
  const Quat held = s.task_T_tool.orientation;
  const double theta0 = 2.0 * M_PI / 180;  // rad
  s.task_T_tool.orientation = Quat(Eigen::AngleAxisd(theta0, Vec3::UnitX())) * held;
  for (int k = 1; k <= 600; ++k) {
    hold.step(s);
    test::advance(s, hold.output().twist);
    if (k % 200 == 0) {
      const double t = k * s.dt;
      EXPECT_NEAR(angle_about(s, held, Vec3::UnitX()), theta0 * std::exp(-t / 0.2), theta0 * 5e-3) << t;
    }
  }
  EXPECT_NEAR(hold.output().sensing[0], theta0 * std::exp(-0.6 / 0.2), theta0 * 5e-3);
}

// Beside a constant accommodation rate A tau (a steady torque through an angular admittance),
// the tilt settles at A tau T instead of growing without end: theta = A tau T (1 - exp(-t/T)).
TEST(OrientationHold, MakesAnAccommodationASpringAndADamper) {
  const double T = 0.2;               // s
  const double rate = 1.0 * 0.05;     // rad/s: 1 rad/s/Nm times 0.05 N m
  OrientationHold hold({.axes = Vec3(1, 1, 0), .time_constant = T, .frame = Frame::kTask});
  Signals s;
  hold.reset(s);
  const Quat held = s.task_T_tool.orientation;
  for (int k = 1; k <= 2000; ++k) {
    hold.step(s);
    Twist v = hold.output().twist;
    v.angular() += s.task_T_tool.rotation().transpose() * Vec3(rate, 0, 0);  // tool frame
    test::advance(s, v);
    if (k % 500 == 0) {
      const double t = k * s.dt;
      EXPECT_NEAR(angle_about(s, held, Vec3::UnitX()), rate * T * (1 - std::exp(-t / T)), rate * T * 1e-2) << t;
    }
  }
  EXPECT_NEAR(angle_about(s, held, Vec3::UnitX()), rate * T, rate * T * 1e-2);  // 0.57 deg, held
}

// A free axis is left alone: a yaw (task z) of 10 deg asks for nothing when only x and y are
// held; held about z in the tool frame of a tool tilted 90 deg about x, task y is tool z.
TEST(OrientationHold, LeavesFreeAxesAloneInTheGivenFrame) {
  OrientationHold task_xy({.axes = Vec3(1, 1, 0), .time_constant = 0.5, .frame = Frame::kTask});
  Signals s;
  task_xy.reset(s);
  s.task_T_tool.orientation = Quat(Eigen::AngleAxisd(10 * M_PI / 180, Vec3::UnitZ()));
  task_xy.step(s);
  EXPECT_LT(task_xy.output().twist.vector.norm(), 1e-15);
  EXPECT_EQ(task_xy.output().sensing[0], 0.0);

  OrientationHold tool_z({.axes = Vec3(0, 0, 1), .time_constant = 0.5, .frame = Frame::kTool});
  Signals t;
  t.task_T_tool.orientation = Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()));  // tool z = task -y
  tool_z.reset(t);
  const double a = 0.01;  // rad about task y, i.e. about tool -z
  t.task_T_tool.orientation = Quat(Eigen::AngleAxisd(a, Vec3::UnitY())) * t.task_T_tool.orientation;
  tool_z.step(t);
  const Vec3 w = tool_z.output().twist.angular();  // tool frame
  EXPECT_NEAR(w.z(), a / 0.5, 1e-9);               // back about tool +z = task -y
  EXPECT_NEAR(w.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.y(), 0.0, 1e-12);
  EXPECT_EQ(tool_z.output().twist.linear(), Vec3::Zero());
}

// Within free_angle it leaves the tool alone; beyond it, the excess decays as exp(-t/T) and the
// tool comes back to the edge of the slack, not to the held orientation.
TEST(OrientationHold, IsSlackWithinItsFreeAngle) {
  const double free = 1.0 * M_PI / 180, T = 0.2;  // rad, s
  OrientationHold hold({.axes = Vec3(1, 1, 0), .time_constant = T, .free_angle = free});
  Signals s;
  hold.reset(s);
  const Quat held = s.task_T_tool.orientation;
  s.task_T_tool.orientation = Quat(Eigen::AngleAxisd(0.9 * free, Vec3::UnitY()));
  hold.step(s);
  EXPECT_EQ(hold.output().twist.vector, Vec6::Zero());
  const double theta0 = 3 * free;
  s.task_T_tool.orientation = Quat(Eigen::AngleAxisd(theta0, Vec3::UnitY()));
  for (int k = 1; k <= 1000; ++k) {
    hold.step(s);
    test::advance(s, hold.output().twist);
    if (k % 250 == 0) {
      const double t = k * s.dt;
      EXPECT_NEAR(angle_about(s, held, Vec3::UnitY()), free + (theta0 - free) * std::exp(-t / T),
                  (theta0 - free) * 5e-3)
          << t;
    }
  }
}

TEST(OrientationHold, RefusesAPartialAxisOrANonPositiveTimeConstant) {
  EXPECT_THROW(OrientationHold({.axes = Vec3(0.5, 0, 0)}), ParamError);
  EXPECT_THROW(OrientationHold({.time_constant = 0.0}), ParamError);
  EXPECT_THROW(OrientationHold({.time_constant = NAN}), ParamError);
  EXPECT_THROW(OrientationHold({.free_angle = -0.1}), ParamError);
}

}  // namespace
}  // namespace smp
