// The supervisor's joint checks on closed-form inputs, for a robot that reports its joints
// (RobotState::joints): a joint passing a position limit, stopped at one by the robot's own
// controller, or faster than its speed limit trips in the cycle it happens, naming the joint; the
// manipulability trips below min_manipulability (0: off); NaN in a joint is caught; a robot
// without joints (count 0) is not checked whatever the arrays hold; nothing allocates.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "smp/control/supervisor.h"
#include "support/alloc_counter.h"

// A named namespace of its own: in CI's unity build this file shares a batch with
// supervisor_test.cc, whose anonymous namespace has a kDt and a kNaN too.
namespace smp::supervisor_joints_test {
namespace {

constexpr double kDt = 1e-3;  // s
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A 6-joint arm at rest in the middle of its limits (+-2 rad, 3 rad/s), well conditioned, its
// sensor sampling every cycle with a reading that changes each sample.
RobotState arm_state(std::int64_t k) {
  RobotState s;
  s.t = static_cast<double>(k) * kDt;
  s.wrench.seq = static_cast<std::uint64_t>(k);
  s.wrench.stamp = s.t;
  s.wrench.wrench.vector[2] = 0.01 * static_cast<double>(k % 5);
  JointStatus& j = s.joints;
  j.count = 6;
  for (int i = 0; i < 6; ++i) {
    j.q[i] = 0.1 * i;
    j.q_min[i] = -2.0;
    j.q_max[i] = 2.0;
    j.qd_max[i] = 3.0;
  }
  j.manipulability = 0.05;  // m^3
  return s;
}

const Wrench kRest(Vec3(0, 0, 1), Vec3::Zero());  // N: under every limit

// Runs cycles until the supervisor trips (or `cycles` pass); returns the cycle it tripped in.
template <class Change>
std::int64_t trip_cycle(Supervisor& sup, Change&& change, std::int64_t cycles = 1000) {
  for (std::int64_t k = 0; k < cycles; ++k) {
    RobotState s = arm_state(k);
    change(s, k);
    const bool ok = sup.sense(s, kRest, k);
    const Twist& out = sup.command(Twist(Vec3(0.01, 0, 0), Vec3::Zero()));
    if (!ok) {
      EXPECT_EQ(out.vector, Vec6::Zero());  // a joint fault stops at once, no retreat
      return k;
    }
  }
  return -1;
}

TEST(SupervisorJoints, AJointPastItsPositionLimitTripsInThatCycle) {
  Supervisor sup(SupervisorLimits{}, kDt);
  // Joint 3 turns up by 1 mrad a cycle from 0.2005 rad: past 2 rad in cycle 1800.
  const std::int64_t k = trip_cycle(
      sup, [](RobotState& s, std::int64_t c) { s.joints.q[2] = 0.2005 + 1e-3 * c; }, 3000);
  EXPECT_EQ(k, 1800);
  const FaultRecord& f = sup.fault();
  EXPECT_EQ(f.kind, FaultKind::kJointPositionLimit);
  EXPECT_EQ(f.channel, FaultChannel::kJointQ3);
  EXPECT_STREQ(channel_name(f.channel), "joint.q3");
  EXPECT_NEAR(f.value, 2.0005, 1e-12);
  EXPECT_EQ(f.limit, 2.0);
  EXPECT_STREQ(fault_name(f.kind), "joint_position_limit");
}

TEST(SupervisorJoints, TheLowerLimitToo) {
  Supervisor sup(SupervisorLimits{}, kDt);
  const std::int64_t k =
      trip_cycle(sup, [](RobotState& s, std::int64_t c) { s.joints.q[5] = -1.9005 - 1e-3 * c; });
  EXPECT_EQ(k, 100);
  EXPECT_EQ(sup.fault().channel, FaultChannel::kJointQ6);
  EXPECT_EQ(sup.fault().limit, -2.0);
}

// The robot's controller held a joint at its limit rather than pass it: the skill's motion
// cannot be followed, which is a fault though the joint is within its limits.
TEST(SupervisorJoints, AJointStoppedAtItsLimitByTheRobotTrips) {
  Supervisor sup(SupervisorLimits{}, kDt);
  const std::int64_t k = trip_cycle(sup, [](RobotState& s, std::int64_t c) {
    if (c >= 40) {
      s.joints.q[4] = -2.0;
      s.joints.position_stopped = 1U << 4;
    }
  });
  EXPECT_EQ(k, 40);
  EXPECT_EQ(sup.fault().kind, FaultKind::kJointPositionLimit);
  EXPECT_EQ(sup.fault().channel, FaultChannel::kJointQ5);
  EXPECT_EQ(sup.fault().value, -2.0);
  EXPECT_EQ(sup.fault().limit, -2.0);
}

TEST(SupervisorJoints, AJointFasterThanItsSpeedLimitTrips) {
  Supervisor sup(SupervisorLimits{}, kDt);
  // Joint 2's speed falls by 10 mrad/s a cycle from -5 mrad/s: below -3 rad/s in cycle 300.
  const std::int64_t k =
      trip_cycle(sup, [](RobotState& s, std::int64_t c) { s.joints.qd[1] = -5e-3 - 1e-2 * c; });
  EXPECT_EQ(k, 300);
  EXPECT_EQ(sup.fault().kind, FaultKind::kJointSpeedLimit);
  EXPECT_EQ(sup.fault().channel, FaultChannel::kJointQd2);
  EXPECT_NEAR(sup.fault().value, -3.005, 1e-12);
  EXPECT_EQ(sup.fault().limit, 3.0);
}

TEST(SupervisorJoints, ANearlySingularPoseTripsBelowTheManipulabilityLimit) {
  SupervisorLimits limits;
  limits.min_manipulability = 0.002;  // m^3
  Supervisor sup(limits, kDt);
  // The manipulability falls by 1e-4 m^3 a cycle from 0.04995 m^3: below 0.002 in cycle 480.
  const std::int64_t k = trip_cycle(sup, [](RobotState& s, std::int64_t c) {
    s.joints.manipulability = 0.04995 - 1e-4 * static_cast<double>(c);
  });
  EXPECT_EQ(k, 480);
  EXPECT_EQ(sup.fault().kind, FaultKind::kSingularPose);
  EXPECT_EQ(sup.fault().channel, FaultChannel::kManipulability);
  EXPECT_NEAR(sup.fault().value, 0.00195, 1e-12);
  EXPECT_EQ(sup.fault().limit, 0.002);

  limits.min_manipulability = 0.0;  // off: the same path to a singular pose runs on
  Supervisor off(limits, kDt);
  EXPECT_EQ(trip_cycle(off,
                       [](RobotState& s, std::int64_t c) {
                         s.joints.manipulability =
                             std::max(0.0, 0.05 - 1e-4 * static_cast<double>(c));
                       }),
            -1);
}

TEST(SupervisorJoints, NonFiniteJointsAreCaught) {
  Supervisor sup(SupervisorLimits{}, kDt);
  EXPECT_EQ(trip_cycle(sup,
                       [](RobotState& s, std::int64_t c) {
                         if (c == 7) s.joints.qd[3] = kNaN;
                       }),
            7);
  EXPECT_EQ(sup.fault().kind, FaultKind::kNonFiniteSensing);
  EXPECT_EQ(sup.fault().channel, FaultChannel::kJointQd4);
}

// An ideal cartesian servo reports no joints: whatever the arrays hold is not looked at.
TEST(SupervisorJoints, ARobotWithoutJointsIsNotChecked) {
  Supervisor sup(SupervisorLimits{}, kDt);
  EXPECT_EQ(trip_cycle(sup,
                       [](RobotState& s, std::int64_t) {
                         s.joints.count = 0;
                         s.joints.q[0] = 10.0;
                         s.joints.qd[1] = kNaN;
                         s.joints.position_stopped = 0xFF;
                         s.joints.manipulability = 0.0;
                       }),
            -1);
}

TEST(SupervisorJoints, CheckingTheJointsAllocatesNothing) {
  Supervisor sup(SupervisorLimits{}, kDt);
  test::AllocationScope scope;
  const std::int64_t k = trip_cycle(
      sup, [](RobotState& s, std::int64_t c) { s.joints.q[0] = 5e-4 + 1e-3 * c; }, 5000);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(k, 2000);
}

}  // namespace
}  // namespace smp::supervisor_joints_test
