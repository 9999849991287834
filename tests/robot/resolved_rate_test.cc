#include "smp/robot/resolved_rate.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "smp/robot/puma560.h"
#include "support/alloc_counter.h"

namespace smp {
namespace {

constexpr double kA2 = 0.4318, kA3 = 0.0203, kD4 = 0.4318;  // m, the PUMA's table

// The braking toward a position limit is off, so that each test sees one stage; its own tests
// turn it on.
const ResolvedRateParams kParams{
    .w0 = 0.01, .lambda_max = 0.05, .period = 0.001, .limit_deceleration = 0.0};

// A gripper: the tool point 150 mm beyond the flange, turned a little.
Pose tool() { return Pose(Vec3(0.01, 0.0, 0.15), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()))); }

// Corke's nominal pose qn = (0, 45, 180, 0, 45, 0) deg, with q3 = -180 deg (the same pose) to
// be inside joint 3's limits.
JointVec nominal() {
  JointVec q;
  q << 0, kPi / 4, -kPi, 0, kPi / 4, 0;
  return q;
}

Mat6 tool_jacobian(const ResolvedRate& rr, const JointVec& q) {
  return rr.arm().jacobian_tool(q, rr.tool());
}

void expect_within_speed_limits(const ResolvedRate& rr, const JointVec& qd) {
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_LE(std::abs(qd[i]), rr.arm().links()[i].qd_max * (1 + 1e-12)) << "joint " << i;
  }
}

TEST(ResolvedRate, ReproducesTheTwistExactlyAtARegularPose) {
  const ResolvedRate rr(puma560(), tool(), kParams);
  const JointVec q = nominal();
  const Twist v(Vec3(0.01, -0.02, 0.015), Vec3(0.05, 0.02, -0.03));  // m/s, rad/s
  const ResolvedRateResult r = rr.step(q, v);
  const Mat6 J = tool_jacobian(rr, q);
  ASSERT_GT(r.manipulability, kParams.w0);
  EXPECT_NEAR(r.manipulability, manipulability(J), 1e-15);
  EXPECT_EQ(r.damping, 0.0);
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_EQ(r.limit, RateLimit::kNone);
  EXPECT_EQ(r.speed_joint, -1);
  EXPECT_EQ(r.position_stopped, 0);
  EXPECT_LT((J * r.qd - v.vector).norm(), 1e-9);
  EXPECT_LT(r.twist_error.vector.norm(), 1e-9);
}

// Below w0 the step is damped least squares with lambda^2 = (1 - (w/w0)^2) lambda_max^2.
TEST(ResolvedRate, IsDampedLeastSquaresBelowW0) {
  const ResolvedRate rr(puma560(), tool(), kParams);
  JointVec q = nominal();
  q[4] = 0.03;  // rad: near the wrist singularity, not on it
  const Mat6 J = tool_jacobian(rr, q);
  const double w = manipulability(J);
  ASSERT_GT(w, 0.0);
  ASSERT_LT(w, kParams.w0);
  const Twist v(Vec3(0.005, 0.002, -0.004), Vec3(0.01, -0.02, 0.005));
  const ResolvedRateResult r = rr.step(q, v);
  ASSERT_EQ(r.limit, RateLimit::kNone);
  const double lambda2 = (1 - (w / kParams.w0) * (w / kParams.w0)) * 0.05 * 0.05;
  EXPECT_NEAR(r.damping, std::sqrt(lambda2), 1e-12);
  const JointVec expected =
      J.transpose() * (J * J.transpose() + lambda2 * Mat6::Identity()).inverse() * v.vector;
  EXPECT_LT((r.qd - expected).norm(), 1e-9 * expected.norm());
  EXPECT_LT((r.twist_error.vector - (v.vector - J * r.qd)).norm(), 1e-12);
}

// At a singular pose: the damping is on, the joints stay within their speed limits however
// the twist is asked, and the part of the twist the arm cannot make is reported.
void expect_singular_pose_handled(const JointVec& q) {
  const ResolvedRate rr(puma560(), tool(), kParams);
  const Mat6 J = tool_jacobian(rr, q);
  ASSERT_LT(manipulability(J), 1e-9) << "not a singular pose: " << q.transpose();
  // The twist direction the arm has lost: J's left singular vector of its smallest value.
  const Eigen::JacobiSVD<Mat6> svd(J, Eigen::ComputeFullU);
  const Vec6 lost = svd.matrixU().col(5);
  const Twist cases[] = {Twist(Vec6(0.1 * lost)),
                         Twist(Vec3(3.0, -2.0, 2.5), Vec3(5.0, -4.0, 6.0)),  // too fast too
                         Twist(Vec6(0.1 * lost + 0.05 * svd.matrixU().col(0)))};
  for (const Twist& v : cases) {
    const ResolvedRateResult r = rr.step(q, v);
    EXPECT_GT(r.damping, 0.0);
    EXPECT_NEAR(r.damping, kParams.lambda_max, 1e-6);  // w ~ 0
    EXPECT_TRUE(r.qd.allFinite());
    expect_within_speed_limits(rr, r.qd);
    EXPECT_LT((r.twist_error.vector - (v.vector - J * r.qd)).norm(), 1e-12);
    // None of the lost direction is made: all of its share of the request is in the error.
    EXPECT_NEAR(r.twist_error.vector.dot(lost), v.vector.dot(lost), 1e-6 * v.vector.norm());
  }
  EXPECT_GT(rr.step(q, cases[0]).twist_error.vector.norm(), 0.099);
  EXPECT_LT(rr.step(q, cases[1]).scale, 1.0);  // damped and then scaled
}

TEST(ResolvedRate, StaysBoundedAtTheWristSingularity) {
  JointVec q;
  q << 0.2, 0.7, -2.9, 0.3, 0.0, -0.4;  // q5 = 0: joints 4 and 6 on one axis
  expect_singular_pose_handled(q);
}

// The elbow is singular when the wrist centre is in the plane of joints 2 and 3: seen from
// joint 3's axis the wrist centre is Rz(q3) (a3, d4), along the upper arm's x2 when
// a3 sin q3 + d4 cos q3 = 0, i.e. q3 = -90 deg + atan2(a3, d4) (arm stretched).
TEST(ResolvedRate, StaysBoundedAtTheElbowSingularity) {
  JointVec q;
  q << 0.1, 0.5, -kPi / 2 + std::atan2(kA3, kD4), 0.4, 0.8, 0.2;
  expect_singular_pose_handled(q);
}

// The shoulder is singular when the wrist centre is over the base, on the vertical plane through
// joint 1's axis normal to the arm: with q1 = 0 and q3 = 0 its x is a2 cos q2 + a3 cos q2 -
// d4 sin q2, 0 at q2 = atan2(a2 + a3, d4).
TEST(ResolvedRate, StaysBoundedAtTheShoulderSingularity) {
  JointVec q;
  q << 0.0, std::atan2(kA2 + kA3, kD4), 0.0, 0.4, 0.8, 0.2;
  ASSERT_NEAR(puma560().flange_pose(q).position.x(), 0.0, 1e-12);  // frame 6 = wrist centre
  expect_singular_pose_handled(q);
}

// Too fast a request is scaled by one factor: the direction is kept and the fastest joint is
// exactly at its limit.
TEST(ResolvedRate, ScalesATooFastRequestSoTheFastestJointIsAtItsLimit) {
  const ResolvedRate rr(puma560(), tool(), kParams);
  const JointVec q = nominal();
  const Twist v(Vec3(1.0, -0.5, 0.8), Vec3(2.0, 1.0, -1.5));
  const Mat6 J = tool_jacobian(rr, q);
  const JointVec raw = J.fullPivLu().solve(v.vector);  // the unlimited answer
  int fastest = 0;
  double worst = 0.0;
  for (int i = 0; i < kArmJoints; ++i) {
    const double ratio = std::abs(raw[i]) / rr.arm().links()[i].qd_max;
    if (ratio > worst) worst = ratio, fastest = i;
  }
  ASSERT_GT(worst, 1.0);
  const ResolvedRateResult r = rr.step(q, v);
  EXPECT_EQ(r.limit, RateLimit::kJointSpeed);
  EXPECT_EQ(r.speed_joint, fastest);
  EXPECT_NEAR(r.scale, 1.0 / worst, 1e-12);
  EXPECT_EQ(std::abs(r.qd[fastest]), rr.arm().links()[fastest].qd_max);
  expect_within_speed_limits(rr, r.qd);
  EXPECT_LT((r.qd - r.scale * raw).norm(), 1e-9 * raw.norm());
  EXPECT_LT((J * r.qd - r.scale * v.vector).norm(), 1e-9);
  EXPECT_LT((r.twist_error.vector - (1 - r.scale) * v.vector).norm(), 1e-9);
}

// A joint that would pass its position limit within the period ends the step on it, and one
// already past it may only come back.
TEST(ResolvedRate, StopsAJointAtItsPositionLimit) {
  const ResolvedRate rr(puma560(), tool(), kParams);
  const double q5_max = rr.arm().links()[4].q_max;
  JointVec q = nominal();
  q[4] = q5_max - 1e-4;  // rad
  JointVec wanted;
  wanted << 0.05, -0.05, 0.1, 0.2, 0.5, -0.1;  // rad/s: joint 5 would pass its limit in 0.2 ms
  const Mat6 J = tool_jacobian(rr, q);
  const Twist v(Vec6(J * wanted));
  const ResolvedRateResult r = rr.step(q, v);
  ASSERT_EQ(r.damping, 0.0);
  EXPECT_EQ(r.limit, RateLimit::kJointPosition);
  EXPECT_EQ(r.position_stopped, 1u << 4);
  EXPECT_NEAR(r.qd[4], 1e-4 / kParams.period, 1e-9);
  EXPECT_NEAR(q[4] + r.qd[4] * kParams.period, q5_max, 1e-12);
  for (int i : {0, 1, 2, 3, 5}) EXPECT_NEAR(r.qd[i], wanted[i], 1e-9) << "joint " << i;
  EXPECT_LT((r.twist_error.vector - J.col(4) * (wanted[4] - r.qd[4])).norm(), 1e-9);

  q[4] = q5_max + 0.01;  // past it
  EXPECT_EQ(rr.step(q, Twist(Vec6(tool_jacobian(rr, q) * wanted))).qd[4], 0.0);
  wanted[4] = -0.5;
  const ResolvedRateResult back = rr.step(q, Twist(Vec6(tool_jacobian(rr, q) * wanted)));
  EXPECT_EQ(back.position_stopped, 0);
  EXPECT_NEAR(back.qd[4], -0.5, 1e-9);
}

// kParams with the braking on, at 10 rad/s^2.
const ResolvedRateParams kBraking{
    .w0 = 0.01, .lambda_max = 0.05, .period = 0.001, .limit_deceleration = 10.0};

// With braking, all joints slow by one factor so that the joint nearing its limit moves no faster
// than sqrt(2 a d): the tool's motion keeps its direction, and is cut by that factor.
TEST(ResolvedRate, BrakesAllJointsByOneFactorNearAPositionLimit) {
  const ResolvedRateParams p = kBraking;
  const ResolvedRate rr(puma560(), tool(), p);
  const double q5_max = rr.arm().links()[4].q_max;
  JointVec q = nominal();
  q[4] = q5_max - 0.002;  // rad: joint 5 may move at sqrt(2 10 0.002) = 0.2 rad/s
  JointVec wanted;
  wanted << 0.05, -0.05, 0.1, 0.2, 0.5, -0.1;  // rad/s
  const Twist v(Vec6(tool_jacobian(rr, q) * wanted));
  const ResolvedRateResult r = rr.step(q, v);
  ASSERT_EQ(r.damping, 0.0);
  EXPECT_EQ(r.limit, RateLimit::kJointBraking);
  EXPECT_EQ(r.brake_joint, 4);
  EXPECT_EQ(r.position_stopped, 0);
  EXPECT_NEAR(r.brake_scale, 0.2 / 0.5, 1e-9);
  EXPECT_LT((r.qd - r.brake_scale * wanted).norm(), 1e-9);
  EXPECT_LT((r.twist_error.vector - (1 - r.brake_scale) * v.vector).norm(), 1e-9);
  // Far from every limit, nothing brakes.
  const ResolvedRateResult free = rr.step(nominal(), v);
  EXPECT_EQ(free.brake_joint, -1);
  EXPECT_EQ(free.brake_scale, 1.0);
}

// Driven at a limit at 1 rad/s, the joint decelerates at a (up to the last step's stop at the
// limit), reaches the limit and does not pass it: the closed form of a uniform deceleration.
TEST(ResolvedRate, AJointDrivenAtItsLimitDeceleratesOntoIt) {
  const ResolvedRateParams p = kBraking;
  const ResolvedRate rr(puma560(), tool(), p);
  const double q5_max = rr.arm().links()[4].q_max;
  JointVec q = nominal();
  q[4] = q5_max - 0.2;  // rad: 0.05 rad is what 1 rad/s needs to stop at 10 rad/s^2
  JointVec wanted = JointVec::Zero();
  wanted[4] = 1.0;  // rad/s
  double qd_before = 1.0, worst_deceleration = 0.0, braking_from = 0.0;
  int steps = 0, stopped_at = -1;
  for (; steps < 2000 && stopped_at < 0; ++steps) {
    const ResolvedRateResult r = rr.step(q, Twist(Vec6(tool_jacobian(rr, q) * wanted)));
    if (r.brake_joint == 4 && braking_from == 0.0) braking_from = q5_max - q[4];
    worst_deceleration = std::max(worst_deceleration, (qd_before - r.qd[4]) / p.period);
    qd_before = r.qd[4];
    q += r.qd * p.period;
    EXPECT_LE(q[4], q5_max + 1e-15);
    if (r.position_stopped != 0) stopped_at = steps;
  }
  ASSERT_GE(stopped_at, 0);
  EXPECT_NEAR(q[4], q5_max, 1e-12);
  // Braking started v^2 / (2 a) = 0.05 rad before the limit (within a step's travel), and took
  // v / a = 0.1 s; the deceleration stayed at a, twice a in the stop's last step at most.
  EXPECT_NEAR(braking_from, 0.05, 1e-3);
  EXPECT_NEAR(stopped_at * p.period, 0.15 + 0.1, 0.01);
  EXPECT_LE(worst_deceleration, 2.0 * p.limit_deceleration);
}

TEST(ResolvedRate, GivesNothingForANonFiniteRequest) {
  const ResolvedRate rr(puma560(), tool(), kParams);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ResolvedRateResult r = rr.step(nominal(), Twist(Vec3(nan, 0, 0), Vec3::Zero()));
  EXPECT_EQ(r.qd, JointVec::Zero());
  EXPECT_EQ(r.scale, 0.0);
  JointVec q = nominal();
  q[2] = nan;
  EXPECT_EQ(rr.step(q, Twist(Vec3(0.01, 0, 0), Vec3::Zero())).qd, JointVec::Zero());
}

TEST(ResolvedRate, RefusesParametersOutOfRange) {
  const DhArm arm = puma560();
  for (const ResolvedRateParams& p :
       {ResolvedRateParams{.w0 = 0.0}, ResolvedRateParams{.lambda_max = 0.0},
        ResolvedRateParams{.period = -1e-3}, ResolvedRateParams{.limit_deceleration = -1.0},
        ResolvedRateParams{.w0 = std::numeric_limits<double>::infinity()}}) {
    EXPECT_THROW(ResolvedRate(arm, tool(), p), std::invalid_argument);
  }
  EXPECT_NO_THROW(ResolvedRate(arm, tool(), kParams));
}

TEST(ResolvedRate, StepAllocatesNothing) {
  const ResolvedRate rr(puma560(), tool(), kParams);
  JointVec wrist = nominal();
  wrist[4] = 0.0;
  const Twist slow(Vec3(0.01, 0, 0.02), Vec3(0, 0.05, 0));
  const Twist fast(Vec3(1.0, -0.5, 0.8), Vec3(2.0, 1.0, -1.5));
  double sink = 0.0;
  test::AllocationScope scope;
  for (const JointVec& q : {nominal(), wrist}) {
    for (const Twist& v : {slow, fast}) sink += rr.step(q, v).qd.sum();
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace smp
