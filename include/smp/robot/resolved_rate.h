#pragma once
// ResolvedRate: the step from a desired tool twist to joint velocities, for an arm at joint
// angles q (rad), by damped least squares:
//   qd = J^T (J J^T + lambda^2 I)^-1 v,   J the tool-frame Jacobian about the tool point,
// with the damping raised only near a singularity, where the manipulability w = |det J| falls
// below w0. The damping is Nakamura and Hanafusa's ("Inverse kinematic solutions with
// singularity robustness for robot manipulator control", ASME J. Dyn. Sys. Meas. Control
// 108(3), 1986: damping only while w < w0); the schedule is the one S. Chiaverini uses on the
// smallest singular value ("Singularity-robust task-priority redundancy resolution for
// real-time kinematic control of robot manipulators", IEEE Trans. Robotics and Automation
// 13(3), 1997), taken here on w:
//   lambda^2 = (1 - (w / w0)^2) lambda_max^2 when w < w0, else 0 (then qd = J^-1 v exactly).
// Then, in this order: all joint velocities are scaled down by one factor so that none exceeds
// its speed limit (the direction of the motion is kept); again by one factor so that no joint
// moves toward a position limit faster than it could stop at it with limit_deceleration,
// |qd_i| <= sqrt(2 a d_i) with d_i the distance left (the joint servo then has a reference it can
// follow, where an instant stop at 1 rad/s made the 25 Hz PD overshoot the limit by 0.2 deg; a PD
// of bandwidth w still lags a decelerating reference by a / w^2, 0.023 deg at 10 rad/s^2);
// and a joint that would pass a position limit within the period is stopped at it (qd set so the
// step ends on the limit, and never moves further outward). The result says what each stage did,
// for a supervisor to report. Params are set once (the constructor may throw); step() is noexcept
// and allocates nothing.
#include <cstdint>

#include "smp/robot/dh_arm.h"

namespace smp {

// Defaults are starting values, not from a source: for the PUMA 560 (robot/puma560.h), w is
// 0.079 m^3 at Corke's nominal pose qn and below 0.01 m^3 in a quarter of uniformly drawn poses
// inside its joint limits.
struct ResolvedRateParams {
  double w0 = 0.01;          // m^3, manipulability |det J| below which damping starts, > 0
  double lambda_max = 0.05;  // damping lambda at w = 0 (m, as J's linear rows), > 0
  double period = 0.001;     // s, the control period the joint velocities are held for, > 0
  // rad/s^2: a joint slows toward a position limit as if braking with this (0: off, the stop
  // alone), >= 0
  double limit_deceleration = 10.0;
};

// Which limit shaped a step's joint velocities (the last stage that did, in the order they act).
enum class RateLimit : std::uint8_t { kNone, kJointSpeed, kJointBraking, kJointPosition };

struct ResolvedRateResult {
  JointVec qd = JointVec::Zero();     // rad/s, the joint velocities to command
  Twist twist_error;                  // desired - J qd: tool frame, about the tool point
  double manipulability = 0.0;        // w = sqrt(det(J J^T)) at q
  double damping = 0.0;               // lambda used (0: the exact inverse)
  double scale = 1.0;                 // (0, 1], the speed limits' uniform factor; 0: no input
  int speed_joint = -1;               // joint (0-based) at its speed limit after scaling; -1: none
  double brake_scale = 1.0;           // (0, 1], the braking's uniform factor
  int brake_joint = -1;               // joint (0-based) braking toward a limit; -1: none
  std::uint8_t position_stopped = 0;  // bit i: joint i stopped at a position limit
  RateLimit limit = RateLimit::kNone;
};

class ResolvedRate {
 public:
  using Params = ResolvedRateParams;

  // The arm, where the tool point is on the flange, and the parameters.
  // @throw std::invalid_argument unless w0, lambda_max and period are finite and above 0, and
  // limit_deceleration finite and >= 0
  ResolvedRate(const DhArm& arm, const Pose& flange_T_tool, const Params& params);

  // Joint velocities for the desired tool twist v_tool (tool frame, about the tool point, m/s
  // and rad/s) at measured joint angles q (rad). A non-finite q or v_tool gives qd = 0, scale 0.
  ResolvedRateResult step(const JointVec& q, const Twist& v_tool) const noexcept;

  const Params& params() const noexcept { return params_; }
  const DhArm& arm() const noexcept { return arm_; }
  const Pose& tool() const noexcept { return flange_T_tool_; }  // flange_T_tool

 private:
  DhArm arm_;
  Pose flange_T_tool_;
  Params params_;
};

}  // namespace smp
