#include "smp/robot/resolved_rate.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace smp {
namespace {

bool positive(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

ResolvedRate::ResolvedRate(const DhArm& arm, const Pose& flange_T_tool, const Params& params)
    : arm_(arm), flange_T_tool_(flange_T_tool), params_(params) {
  if (!positive(params.w0)) throw std::invalid_argument("ResolvedRate: w0 must be above 0");
  if (!positive(params.lambda_max)) {
    throw std::invalid_argument("ResolvedRate: lambda_max must be above 0");
  }
  if (!positive(params.period))
    throw std::invalid_argument("ResolvedRate: period must be above 0 s");
  if (!(std::isfinite(params.limit_deceleration) && params.limit_deceleration >= 0.0)) {
    throw std::invalid_argument("ResolvedRate: limit_deceleration must be finite and >= 0");
  }
  if (!flange_T_tool.position.allFinite() || !flange_T_tool.orientation.coeffs().allFinite()) {
    throw std::invalid_argument("ResolvedRate: flange_T_tool must be finite");
  }
}

ResolvedRateResult ResolvedRate::step(const JointVec& q, const Twist& v_tool) const noexcept {
  ResolvedRateResult r;
  if (!q.allFinite() || !v_tool.allFinite()) {
    r.twist_error = v_tool;
    r.scale = 0.0;
    return r;
  }
  const Mat6 J = arm_.jacobian_tool(q, flange_T_tool_);
  const Vec6& v = v_tool.vector;

  // Damped least squares, the damping raised only below w0.
  r.manipulability = manipulability(J);
  double lambda2 = 0.0;
  if (r.manipulability < params_.w0) {
    const double x = r.manipulability / params_.w0;
    lambda2 = (1.0 - x * x) * params_.lambda_max * params_.lambda_max;
  }
  r.damping = std::sqrt(lambda2);
  JointVec qd;
  if (lambda2 > 0.0) {
    const Mat6 A = J * J.transpose() + lambda2 * Mat6::Identity();
    qd = J.transpose() * A.ldlt().solve(v);
  } else {
    qd = J.partialPivLu().solve(v);
  }

  // One factor for all joints, so that the fastest is at its speed limit.
  const DhArm::Links& links = arm_.links();
  double worst = 1.0;  // largest |qd_i| / qd_max_i above 1
  for (int i = 0; i < kArmJoints; ++i) {
    const double ratio = std::abs(qd[i]) / links[i].qd_max;
    if (ratio > worst) {
      worst = ratio;
      r.speed_joint = i;
    }
  }
  if (r.speed_joint >= 0) {
    r.scale = 1.0 / worst;
    qd *= r.scale;
    qd[r.speed_joint] = std::copysign(links[r.speed_joint].qd_max, qd[r.speed_joint]);
  }

  // One factor for all joints, so that none moves toward a position limit faster than it could
  // stop at it: |qd_i| <= sqrt(2 a d_i).
  const double a = params_.limit_deceleration;
  if (a > 0.0) {
    double brake = 1.0;
    for (int i = 0; i < kArmJoints; ++i) {
      const DhLink& l = links[i];
      const double left = qd[i] > 0.0 ? l.q_max - q[i] : q[i] - l.q_min;  // rad, ahead of it
      const double cap = std::sqrt(2.0 * a * std::max(0.0, left));        // rad/s
      if (std::abs(qd[i]) * brake > cap) {
        brake = cap / std::abs(qd[i]);
        r.brake_joint = i;
      }
    }
    if (r.brake_joint >= 0) {
      r.brake_scale = brake;
      qd *= brake;
    }
  }

  // A joint that would pass a position limit within the period ends the step on it.
  const double dt = params_.period;
  for (int i = 0; i < kArmJoints; ++i) {
    const DhLink& l = links[i];
    double bounded = qd[i];
    if (qd[i] > 0.0 && q[i] + qd[i] * dt > l.q_max) bounded = std::max(0.0, (l.q_max - q[i]) / dt);
    if (qd[i] < 0.0 && q[i] + qd[i] * dt < l.q_min) bounded = std::min(0.0, (l.q_min - q[i]) / dt);
    if (bounded != qd[i]) {
      qd[i] = bounded;
      r.position_stopped = static_cast<std::uint8_t>(r.position_stopped | (1u << i));
    }
  }

  r.qd = qd;
  r.twist_error = Twist(Vec6(v - J * qd));
  r.limit = r.position_stopped != 0 ? RateLimit::kJointPosition
            : r.brake_joint >= 0    ? RateLimit::kJointBraking
            : r.speed_joint >= 0    ? RateLimit::kJointSpeed
                                    : RateLimit::kNone;
  return r;
}

}  // namespace smp
