#pragma once
// What the emulated controller makes of the command external_control.urscript holds, one
// controller cycle at a time: the joint speeds (rad/s) or the TCP twist (base frame) it commands
// the arm, per the script's motion threads and the URScript functions they call:
//  - SPEEDL: speedl(twist, 40.0, steptime): the TCP twist (base axes, m/s and rad/s) goes toward
//    the target at 40 m/s^2 (40 rad/s^2) at most.
//  - SPEEDJ: speedj(qd, 40.0, steptime): the joint speeds go toward the target with the leading
//    joint at 40 rad/s^2, the others in proportion.
//  - SERVOJ: set_servo_setpoint(q) takes a new target unless a joint would have to move faster
//    than JOINT_IGNORE_SPEED (20 rad/s) to reach it in a step, from the last target or from where
//    the arm is; a cycle without a new target extrapolates it by the target joint speeds;
//    servoj(q, t=steptime, lookahead_time, gain) then follows it. UR does not publish servoj's
//    filter: here the joints are commanded their offset from the target over the lookahead time
//    (a first-order lag of time constant lookahead_time: a ramp is followed lookahead_time
//    behind; gain is not modelled).
//  - IDLE, STOPPED, a mode the emulator does not run, a script that ended, a program that is not
//    running: stopj(4.0): the joints come to rest with the leading one at 4 rad/s^2.
// Entering a joint mode from SPEEDL starts from the joint speeds the arm has. No allocation.
#include <cstdint>

#include "smp/robot/dh_arm.h"
#include "smp/spatial/types.h"
#include "smp/ursim/external_control.h"

namespace smp::ursim {

struct ScriptMotionConfig {
  double speedl_acceleration = 40.0;   // m/s^2 and rad/s^2: speedl(twist, 40.0, steptime)
  double speedj_acceleration = 40.0;   // rad/s^2, leading joint: speedj(qd, 40.0, steptime)
  double stopj_deceleration = 4.0;     // rad/s^2, leading joint: STOPJ_ACCELERATION
  double joint_ignore_speed = 20.0;    // rad/s: JOINT_IGNORE_SPEED, a servoj step refused above
  double servoj_lookahead_time = 0.03; // s: the lookahead_time the driver filled into servoj()
};

// What the arm is to do this cycle: a TCP twist (SPEEDL) or joint speeds (every other mode).
struct MotionCommand {
  bool cartesian = false;
  Vec6 twist_base = Vec6::Zero();  // cartesian: [v; w] of the TCP, base axes, m/s and rad/s
  JointVec qd = JointVec::Zero();  // otherwise: rad/s
};

class ScriptMotion {
 public:
  explicit ScriptMotion(ScriptMotionConfig config = {}) noexcept : config_(config) {}

  // One cycle of dt (s): `command` as the script holds it, the arm at q with joint speeds qd
  // (rad/s) and TCP twist twist_base (base axes), `running` whether the controller lets the
  // program move the arm (robot RUNNING, safety NORMAL, program playing).
  MotionCommand step(const ScriptCommand& command, bool running, const JointVec& q,
                     const JointVec& qd, const Vec6& twist_base, double dt) noexcept;

  // The running program's servoj() lookahead_time (s, > 0).
  void set_servoj_lookahead_time(double t) noexcept { config_.servoj_lookahead_time = t; }

  // SERVOJ: commands refused (JOINT_IGNORE_SPEED) and cycles extrapolated so far.
  std::uint64_t servo_refused() const noexcept { return servo_refused_; }
  std::uint64_t servo_extrapolated() const noexcept { return servo_extrapolated_; }

 private:
  MotionCommand stop(double dt) noexcept;

  ScriptMotionConfig config_;
  ControlMode mode_ = ControlMode::kUninitialized;  // what the last cycle ran
  Vec6 twist_ = Vec6::Zero();       // SPEEDL's commanded twist, base axes
  JointVec qd_ = JointVec::Zero();  // the joint modes' commanded speeds, rad/s
  JointVec servo_q_ = JointVec::Zero();       // SERVOJ: cmd_servo_q, rad
  JointVec servo_q_last_ = JointVec::Zero();  // ... and cmd_servo_q_last
  std::uint64_t messages_ = 0;                // the script's messages at the last cycle
  std::uint64_t servo_refused_ = 0, servo_extrapolated_ = 0;
};

}  // namespace smp::ursim
