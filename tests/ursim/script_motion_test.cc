// What the emulated script's modes command, against the closed forms of the URScript calls they
// stand for: speedl's and speedj's ramps at 40 (m or rad)/s^2, stopj's 4 rad/s^2 with the joints
// in proportion, servoj's first-order lag of the lookahead time, its refusal of a step faster
// than JOINT_IGNORE_SPEED and its extrapolation between targets.
#include "smp/ursim/script_motion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace smp::ursim {
namespace {

constexpr double kDt = 0.002;  // s, the controller's period

ScriptCommand command(ControlMode mode, const JointVec& target, std::uint64_t messages) {
  ScriptCommand c;
  c.mode = mode;
  c.running = true;
  c.messages = messages;
  for (int i = 0; i < 6; ++i) c.target[static_cast<std::size_t>(i)] = target[i];
  return c;
}

TEST(ScriptMotion, SpeedlRampsTheTwistAt40) {
  ScriptMotion motion;
  JointVec target;
  target << 0.1, 0, 0, 0, 0, 0.5;  // m/s, rad/s
  const ScriptCommand c = command(ControlMode::kSpeedL, target, 1);
  const JointVec zero = JointVec::Zero();
  for (int k = 1; k <= 8; ++k) {
    const MotionCommand m = motion.step(c, true, zero, zero, Vec6::Zero(), kDt);
    ASSERT_TRUE(m.cartesian);
    EXPECT_NEAR(m.twist_base[0], std::min(40.0 * kDt * k, 0.1), 1e-12) << k;
    EXPECT_NEAR(m.twist_base[5], std::min(40.0 * kDt * k, 0.5), 1e-12) << k;
    EXPECT_EQ(m.twist_base[1], 0.0);
  }
}

TEST(ScriptMotion, SpeedjRampsTheLeadingJointAt40AndTheOthersInProportion) {
  ScriptMotion motion;
  JointVec target;
  target << 0.4, -0.2, 0, 0, 0, 0.1;  // rad/s: joint 1 leads, 0.4 / 0.08 = 5 cycles
  const ScriptCommand c = command(ControlMode::kSpeedJ, target, 1);
  const JointVec zero = JointVec::Zero();
  for (int k = 1; k <= 6; ++k) {
    const MotionCommand m = motion.step(c, true, zero, zero, Vec6::Zero(), kDt);
    ASSERT_FALSE(m.cartesian);
    const double fraction = std::min(40.0 * kDt * k / 0.4, 1.0);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(m.qd[i], fraction * target[i], 1e-12) << k << " " << i;
  }
}

TEST(ScriptMotion, IdleStopsAsStopjAt4InProportion) {
  ScriptMotion motion;
  JointVec target;
  target << 0.4, -0.2, 0, 0, 0, 0.1;
  const JointVec zero = JointVec::Zero();
  for (int k = 0; k < 10; ++k)
    motion.step(command(ControlMode::kSpeedJ, target, 1), true, zero, zero, Vec6::Zero(), kDt);
  // 0.4 rad/s at 4 rad/s^2: 0.1 s, 50 cycles; half way at 25.
  MotionCommand m;
  for (int k = 1; k <= 25; ++k)
    m = motion.step(command(ControlMode::kIdle, zero, 2), true, zero, zero, Vec6::Zero(), kDt);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(m.qd[i], 0.5 * target[i], 1e-9) << i;
  for (int k = 26; k <= 50; ++k)
    m = motion.step(command(ControlMode::kIdle, zero, 2), true, zero, zero, Vec6::Zero(), kDt);
  EXPECT_NEAR(m.qd.norm(), 0.0, 1e-9);
  // A script that ended stops the same way; a controller that stops the program, at once.
  for (int k = 0; k < 10; ++k)
    motion.step(command(ControlMode::kSpeedJ, target, 3), true, zero, zero, Vec6::Zero(), kDt);
  ScriptCommand ended = command(ControlMode::kSpeedJ, target, 3);
  ended.running = false;
  m = motion.step(ended, true, zero, zero, Vec6::Zero(), kDt);
  EXPECT_NEAR(m.qd[0], 0.4 - 4.0 * kDt, 1e-12);
  m = motion.step(ended, false, zero, zero, Vec6::Zero(), kDt);
  EXPECT_EQ(m.qd.norm(), 0.0);
}

TEST(ScriptMotion, LeavingSpeedlTheJointsStopFromTheSpeedsTheyHave) {
  ScriptMotion motion;
  JointVec twist;
  twist << 0.05, 0, 0, 0, 0, 0;
  const JointVec zero = JointVec::Zero();
  motion.step(command(ControlMode::kSpeedL, twist, 1), true, zero, zero, Vec6::Zero(), kDt);
  JointVec qd;  // rad/s, what the arm does for that twist
  qd << 0.0, 0.12, -0.2, 0.08, 0.0, 0.0;
  const MotionCommand m =
      motion.step(command(ControlMode::kIdle, zero, 2), true, zero, qd, Vec6::Zero(), kDt);
  EXPECT_NEAR(m.qd[2], -0.2 + 4.0 * kDt, 1e-12);  // the leading joint
  EXPECT_NEAR(m.qd[1], 0.12 * (1.0 - 4.0 * kDt / 0.2), 1e-12);
}

// An arm that moves exactly as commanded: q += qd dt.
struct IdealArm {
  JointVec q = JointVec::Zero();
  MotionCommand step(ScriptMotion& motion, const ScriptCommand& c) {
    const MotionCommand m = motion.step(c, true, q, JointVec::Zero(), Vec6::Zero(), kDt);
    q += m.qd * kDt;
    return m;
  }
};

TEST(ScriptMotion, ServojFollowsAStepAsAFirstOrderLagOfTheLookaheadTime) {
  ScriptMotionConfig config;
  config.servoj_lookahead_time = 0.03;  // s, the driver's default
  ScriptMotion motion(config);
  IdealArm arm;
  JointVec target = JointVec::Zero();
  target[3] = 0.02;  // rad: under 20 rad/s x 2 ms, taken
  for (int k = 1; k <= 40; ++k) {
    arm.step(motion, command(ControlMode::kServoJ, target, static_cast<std::uint64_t>(k)));
    // e_k = e_0 (1 - dt / tau)^k
    EXPECT_NEAR(target[3] - arm.q[3], 0.02 * std::pow(1.0 - kDt / 0.03, k), 1e-12) << k;
  }
  EXPECT_EQ(motion.servo_refused(), 0u);
}

TEST(ScriptMotion, ServojFollowsARampALookaheadBehind) {
  ScriptMotionConfig config;
  config.servoj_lookahead_time = 0.05;
  ScriptMotion motion(config);
  IdealArm arm;
  const double v = 0.3;  // rad/s, joint 6
  JointVec target = JointVec::Zero();
  for (int k = 1; k <= 500; ++k) {
    target[5] = v * kDt * k;
    arm.step(motion, command(ControlMode::kServoJ, target, static_cast<std::uint64_t>(k)));
  }
  // The lag of a first-order filter behind a ramp: v tau, less the one step the arm takes.
  EXPECT_NEAR(target[5] - arm.q[5], v * (0.05 - kDt), 1e-6);
  // No new target for 10 cycles: the target goes on at its speed, the arm with it.
  const std::uint64_t last = 500;
  for (int k = 1; k <= 10; ++k) arm.step(motion, command(ControlMode::kServoJ, target, last));
  EXPECT_EQ(motion.servo_extrapolated(), 10u);
  EXPECT_NEAR(arm.q[5], v * kDt * 510 - v * (0.05 - kDt), 1e-6);
}

TEST(ScriptMotion, ServojRefusesAStepFasterThanTheJointIgnoreSpeed) {
  ScriptMotion motion;
  IdealArm arm;
  JointVec target = JointVec::Zero();
  target[0] = 0.01;
  arm.step(motion, command(ControlMode::kServoJ, target, 1));
  JointVec jump = target;
  jump[0] = 0.01 + 0.05;  // rad in 2 ms: 25 rad/s > 20 rad/s, from the target and from the arm
  for (int k = 2; k < 200; ++k) arm.step(motion, command(ControlMode::kServoJ, jump, k));
  EXPECT_EQ(motion.servo_refused(), 198u);
  EXPECT_NEAR(arm.q[0], 0.01, 1e-6);  // it held the last target it took
}

}  // namespace
}  // namespace smp::ursim
