#include "smp/ursim/script_motion.h"

#include <algorithm>
#include <cmath>

namespace smp::ursim {
namespace {

// `from` toward `to` by at most `step` in norm (speedl's ramp of a vector of three).
Vec3 ramp_norm(const Vec3& from, const Vec3& to, double step) noexcept {
  const Vec3 change = to - from;
  const double n = change.norm();
  return n > step ? Vec3(from + change * (step / n)) : to;
}

// `from` toward `to` with the joint that changes most by at most `step` (speedj's and stopj's
// leading axis), the others in proportion.
JointVec ramp_leading(const JointVec& from, const JointVec& to, double step) noexcept {
  const JointVec change = to - from;
  const double lead = change.cwiseAbs().maxCoeff();
  return lead > step ? JointVec(from + change * (step / lead)) : to;
}

bool joint_mode(ControlMode mode) noexcept {
  return mode == ControlMode::kSpeedJ || mode == ControlMode::kServoJ;
}

JointVec joints_of(const std::array<double, 6>& target) noexcept {
  return JointVec(target[0], target[1], target[2], target[3], target[4], target[5]);
}

}  // namespace

MotionCommand ScriptMotion::stop(double dt) noexcept {
  mode_ = ControlMode::kIdle;
  qd_ = ramp_leading(qd_, JointVec::Zero(), config_.stopj_deceleration * dt);
  MotionCommand out;
  out.qd = qd_;
  return out;
}

MotionCommand ScriptMotion::step(const ScriptCommand& command, bool running, const JointVec& q,
                                 const JointVec& qd, const Vec6& twist_base, double dt) noexcept {
  MotionCommand out;
  if (!running) {  // brakes on, or the safety system stopped the arm
    mode_ = ControlMode::kUninitialized;
    twist_.setZero();
    qd_.setZero();
    messages_ = command.messages;
    return out;
  }
  const bool fresh = command.messages != messages_;  // a message arrived since the last cycle
  messages_ = command.messages;
  const ControlMode mode = command.running ? command.mode : ControlMode::kStopped;
  // Leaving SPEEDL, the joints start from the speeds they have; entering it, the twist.
  if (mode_ == ControlMode::kSpeedL && mode != ControlMode::kSpeedL) qd_ = qd;
  if (mode_ != ControlMode::kSpeedL && mode == ControlMode::kSpeedL)
    twist_ = joint_mode(mode_) || mode_ == ControlMode::kIdle ? twist_base : Vec6(Vec6::Zero());

  switch (mode) {
    case ControlMode::kSpeedL: {
      mode_ = mode;
      const double step = config_.speedl_acceleration * dt;
      twist_.head<3>() = ramp_norm(twist_.head<3>(), Vec3(command.target[0], command.target[1],
                                                          command.target[2]), step);
      twist_.tail<3>() = ramp_norm(twist_.tail<3>(), Vec3(command.target[3], command.target[4],
                                                          command.target[5]), step);
      out.cartesian = true;
      out.twist_base = twist_;
      return out;
    }
    case ControlMode::kSpeedJ:
      mode_ = mode;
      qd_ = ramp_leading(qd_, joints_of(command.target), config_.speedj_acceleration * dt);
      out.qd = qd_;
      return out;
    case ControlMode::kServoJ: {
      if (mode_ != ControlMode::kServoJ) {  // the script: cmd_servo_q = get_joint_positions()
        servo_q_ = q;
        servo_q_last_ = q;
      }
      mode_ = mode;
      if (fresh) {  // set_servo_setpoint(q)
        const JointVec target = joints_of(command.target);
        const double limit = config_.joint_ignore_speed * dt;  // rad, the largest step taken
        const bool from_target = ((target - servo_q_).cwiseAbs().array() <= limit).all();
        const bool from_arm = ((target - q).cwiseAbs().array() <= limit).all();
        if (from_target || from_arm) {
          servo_q_last_ = servo_q_;
          servo_q_ = target;
        } else {  // ignored: the target holds
          servo_q_last_ = servo_q_;
          ++servo_refused_;
        }
      } else {  // extrapolate(): on by the target's speed
        const JointVec speed = servo_q_ - servo_q_last_;
        servo_q_last_ = servo_q_;
        servo_q_ += speed;
        ++servo_extrapolated_;
      }
      qd_ = (servo_q_ - q) / std::max(config_.servoj_lookahead_time, dt);  // servoj()
      out.qd = qd_;
      return out;
    }
    default:
      return stop(dt);
  }
}

}  // namespace smp::ursim
