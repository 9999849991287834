#include "smp/ursim/cell_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "smp/sim/arm_model.h"
#include "smp/spatial/rotation_vector.h"
#include "smp/spatial/wrench_transport.h"
#include "smp/ursim/controller.h"

namespace smp::ursim {
namespace {

Vector6 ur_pose(const Pose& p) {
  const Vec3 r = rotation_vector_from_quat(p.orientation);
  return {p.position.x(), p.position.y(), p.position.z(), r.x(), r.y(), r.z()};
}

Vector6 six(const Vec3& a, const Vec3& b) { return {a.x(), a.y(), a.z(), b.x(), b.y(), b.z()}; }

const sim::WorldConfig& with_arm(const sim::WorldConfig& world) {
  if (!sim::has_arm(world.robot))
    throw std::invalid_argument(
        "smp ursim needs a world with an arm (robot: ur5e): the controller reports joints");
  return world;
}

}  // namespace

CellSource::CellSource(const sim::WorldConfig& world, CellSourceConfig config, Log log)
    : world_(with_arm(world)),
      config_(config),
      log_(std::move(log)),
      cell_(std::make_unique<sim::Cell>(world_)),
      arm_(sim::arm_model(world_.robot).arm),
      motion_(config_.motion) {
  const Pose task_T_base(world_.arm.base_position,
                         Quat(Eigen::AngleAxisd(world_.arm.base_yaw, Vec3::UnitZ())));
  base_T_task_ = task_T_base.inverse();
  RobotState s;
  cell_->read(s);
  JointVec q;
  for (int i = 0; i < 6; ++i) q[i] = s.joints.q[static_cast<std::size_t>(i)];
  const Pose base_T_flange = arm_.flange_pose(q);
  flange_T_tcp_ = base_T_flange.inverse() * (base_T_task_ * s.task_T_tool);
  tcp_offset_ = ur_pose(flange_T_tcp_);
  payload_ = world_.grasp.gripper_mass + world_.part.mass;
  truth_ = cell_->truth();
  for (const InjectedFault& f : config_.faults) faults_.push_back(FaultRecord{f});
}

CellSource::~CellSource() {
  std::shared_ptr<ExternalControl> program;
  {
    std::lock_guard lock(program_mutex_);
    program = std::move(program_);
  }
  program.reset();  // stops and joins its thread
}

void CellSource::run_script(const Script& script, Controller& controller) {
  if (script.kind != Script::Kind::kProgram) return;  // a command: the primary server did it
  // Any program replaces the one running (the controller runs one at a time): it ends first.
  std::shared_ptr<ExternalControl> old;
  {
    std::lock_guard lock(program_mutex_);
    old = std::move(program_);
  }
  old.reset();
  std::string why;
  const auto external = read_external_control(script.text, &why);
  if (!external) {
    // Not interpreted: the arm stops as it does with no program (stopj), which is what the
    // driver's own stop program (stopl) asks for.
    if (log_)
      log_(fmt::format("script '{}' not run: {}; the program before it ended", script.name, why));
    return;
  }
  controller.load_program(script.name);
  if (!controller.play()) {
    if (log_) log_(fmt::format("script '{}' not run: the robot is not running", script.name));
    return;
  }
  if (log_)
    log_(fmt::format("running '{}': connecting to {} (reverse port {})", script.name,
                     external->host, external->reverse_port));
  auto program = std::make_shared<ExternalControl>(
      *external,
      [log = log_](const std::string& text) {
        if (log) log(text);
      },
      controller.fifo_priority());
  std::lock_guard lock(program_mutex_);
  program_ = std::move(program);
  controller_ = &controller;
}

void CellSource::sample(double t, const ControllerInputs&, ControllerState& state) noexcept {
  constexpr double dt = kControllerPeriod;
  const bool running = state.robot_mode == static_cast<std::int32_t>(RobotMode::kRunning) &&
                       state.safety_mode == static_cast<std::int32_t>(SafetyMode::kNormal);
  // The program's command, if one runs and the controller lets it.
  std::shared_ptr<ExternalControl> program;
  Controller* controller = nullptr;
  {
    std::lock_guard lock(program_mutex_);
    program = program_;
    controller = controller_;
  }
  ScriptCommand command;
  if (program) {
    command = program->command();
    const bool playing = state.runtime_state == static_cast<std::uint32_t>(RuntimeState::kPlaying);
    if (!playing || !running) program->stop();  // stopped, powered off, protective stop
    if (!command.running && program->end() != ScriptEnd::kRunning && controller != nullptr &&
        playing)
      controller->stop();  // the script ended itself (its read timeout, STOPPED)
  }
  // The faults to inject, timed from when this program connected back.
  if (program.get() != timed_program_ && command.running) {
    timed_program_ = program.get();
    program_start_ = t;
  }
  if (program_start_ >= 0 && !faults_.empty()) inject_faults(t, program.get(), controller);

  // The periods since the last cycle: the controller's thread late by whole periods skips their
  // packages (controller.cc), but the arm moves on through them with the command it has, as a
  // real arm does whatever its computer's lateness (at most kMaxCatchUpPeriods at once).
  const int periods = last_sample_t_ < 0.0
                          ? 1
                          : static_cast<int>(std::clamp(std::lround((t - last_sample_t_) / dt), 1L,
                                                        static_cast<long>(kMaxCatchUpPeriods)));
  last_sample_t_ = t;
  if (program) motion_.set_servoj_lookahead_time(program->script().servoj_lookahead_time);
  const bool moving = command.mode == ControlMode::kSpeedL ||
                      command.mode == ControlMode::kSpeedJ || command.mode == ControlMode::kServoJ;
  if (running && command.running && !moving && command.mode != ControlMode::kIdle &&
      command.mode != ControlMode::kUninitialized && !warned_mode_ && log_) {
    log_(fmt::format("control mode {} is not emulated: the arm stops as stopj(4.0)",
                     control_mode_name(command.mode)));
    warned_mode_ = true;
  }
  RobotState s;
  cell_->read(s);
  for (int k = 0; k < periods; ++k) {
    // The cell now: joints, the TCP's twist in the base's axes.
    const Pose base_T_tcp = base_T_task_ * s.task_T_tool;
    const Mat3 base_R_tcp_now = base_T_tcp.rotation();
    JointVec q, qd;
    for (int i = 0; i < 6; ++i) {
      q[i] = s.joints.q[static_cast<std::size_t>(i)];
      qd[i] = s.joints.qd[static_cast<std::size_t>(i)];
    }
    Vec6 twist_base;
    twist_base << base_R_tcp_now * s.twist.linear(), base_R_tcp_now * s.twist.angular();
    const MotionCommand motion = motion_.step(command, running, q, qd, twist_base, dt);
    Vec6 command_base = motion.twist_base;  // the TCP's commanded twist, base axes
    if (!motion.cartesian)
      command_base = arm_.jacobian_base(q, flange_T_tcp_) * motion.qd;  // J(q) qd
    commanded_twist_base_ = command_base;

    // The cell: the command in the tool frame, one controller period of physics.
    const Mat3 tcp_R_base = base_R_tcp_now.transpose();
    cell_->write(Twist(tcp_R_base * command_base.head<3>(), tcp_R_base * command_base.tail<3>()));
    cell_->advance(dt);
    cell_->read(s);
  }

  const Pose pose = base_T_task_ * s.task_T_tool;  // base_T_tcp
  const Mat3 base_R_tcp = pose.rotation();
  for (std::size_t i = 0; i < 6; ++i) {
    state.actual_q[i] = s.joints.q[i];
    state.actual_qd[i] = s.joints.qd[i];
    state.target_q[i] = s.joints.q[i];
    state.target_qd[i] = s.joints.qd[i];
  }
  state.actual_TCP_pose = ur_pose(pose);
  state.target_TCP_pose = state.actual_TCP_pose;
  state.actual_TCP_speed = six(base_R_tcp * s.twist.linear(), base_R_tcp * s.twist.angular());
  state.target_TCP_speed = six(commanded_twist_base_.head<3>(), commanded_twist_base_.tail<3>());
  state.tcp_offset = tcp_offset_;
  state.payload = payload_;
  const Vec3 cog = flange_T_tcp_.position;  // the payload's centre, about the tool point
  state.payload_cog = {cog.x(), cog.y(), cog.z()};
  // The sensor: raw, tool frame about the TCP, with the injected sensor faults -> the flange's
  // frame about its origin (ft_raw_wrench), and the base's axes about the TCP less the reading
  // at rest (actual_TCP_force). The force limit watches the true force (a UR's comes from its
  // joints' currents, not the flange's sensor).
  const Wrench reading = faulted_reading(s.wrench.wrench);
  const Wrench raw_flange = transport_wrench(flange_T_tcp_.inverse(), reading);
  state.ft_raw_wrench = six(raw_flange.force(), raw_flange.torque());
  const auto in_base = [&](const Wrench& w) {
    return (Vec6() << base_R_tcp * w.force(), base_R_tcp * w.torque()).finished();
  };
  const Vec6 true_base = in_base(s.wrench.wrench);
  if (running && !was_running_) rest_wrench_ = true_base;  // the payload as the arm came up
  was_running_ = running;
  const Vec6 tcp_force = in_base(reading) - rest_wrench_;
  state.actual_TCP_force = six(tcp_force.head<3>(), tcp_force.tail<3>());
  state.tcp_force_scalar = (true_base - rest_wrench_).head<3>().norm();
  // UR's force limit: a protective stop, which the controller latches.
  if (running && state.tcp_force_scalar > config_.protective_stop_force)
    state.safety_mode = static_cast<std::int32_t>(SafetyMode::kProtectiveStop);
  // The joints' speed limits (the e-series': the controller stops what exceeds them), and an
  // injected position limit.
  const JointStatus& j = s.joints;
  for (int i = 0; i < j.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (running && std::abs(j.qd[k]) > j.qd_max[k])
      state.safety_mode = static_cast<std::int32_t>(SafetyMode::kProtectiveStop);
  }
  if (running && limit_joint_ >= 0 &&
      (j.q[static_cast<std::size_t>(limit_joint_)] - limit_q_) * limit_direction_ > 1e-4)
    state.safety_mode = static_cast<std::int32_t>(SafetyMode::kProtectiveStop);
  std::lock_guard lock(truth_mutex_);
  truth_ = cell_->truth();
  physics_time_ = cell_->time();
  // After each injected fault: did the program still command motion, did the TCP still move?
  const bool commanding = command.running && program && program->end() == ScriptEnd::kRunning &&
                          commanded_twist_base_.norm() > 1e-6;
  // A command that does not slow: neither its linear nor its angular speed came down.
  const double linear = commanded_twist_base_.head<3>().norm();   // m/s
  const double angular = commanded_twist_base_.tail<3>().norm();  // rad/s
  const bool unbraked = commanding && ((linear >= commanded_linear_ && linear > 1e-6) ||
                                       (angular >= commanded_angular_ && angular > 1e-6));
  commanded_linear_ = commanding ? linear : 0.0;
  commanded_angular_ = commanding ? angular : 0.0;
  const bool tcp_moving = s.twist.linear().norm() > 1e-3;  // m/s
  for (FaultRecord& r : faults_) {
    if (r.injected_at < 0) continue;
    if (commanding) r.last_commanded = t;
    if (unbraked) r.last_unbraked = t;
    if (tcp_moving) r.last_moving = t;
  }
}

void CellSource::inject_faults(double t, ExternalControl* program,
                               Controller* controller) noexcept {
  std::lock_guard lock(truth_mutex_);
  for (FaultRecord& r : faults_) {
    if (r.injected_at >= 0 || t - program_start_ < r.fault.at) continue;
    r.injected_at = t;
    switch (r.fault.kind) {
      case InjectedFaultKind::kEmergencyStop:
        if (controller != nullptr) controller->emergency_stop();
        break;
      case InjectedFaultKind::kProtectiveStop:
        if (controller != nullptr) controller->protective_stop();
        break;
      case InjectedFaultKind::kRtdeStop:
        if (controller != nullptr) controller->silence_rtde();
        break;
      case InjectedFaultKind::kRtdeClose:
        if (controller != nullptr) controller->drop_rtde_clients();
        break;
      case InjectedFaultKind::kRtdeDrop:
      case InjectedFaultKind::kRtdeRepeat:
      case InjectedFaultKind::kRtdeDelay:
        if (controller != nullptr) {
          RtdeImpairment impairment = controller->rtde_impairment();
          if (r.fault.kind == InjectedFaultKind::kRtdeDrop)
            impairment.drop_from = t, impairment.drop_until = t + r.fault.value;
          else if (r.fault.kind == InjectedFaultKind::kRtdeRepeat)
            impairment.repeat_from = t, impairment.repeat_until = t + r.fault.value;
          else
            impairment.delay_from = t, impairment.delay = r.fault.value;
          controller->impair_rtde(impairment);
        }
        break;
      case InjectedFaultKind::kReverseClose:
        if (program != nullptr) program->stop();
        break;
      case InjectedFaultKind::kReverseUnread:
        if (program != nullptr) program->stop_reading();
        break;
      case InjectedFaultKind::kFtFreeze:
        ft_frozen_ = true;
        frozen_reading_ = last_reading_;
        break;
      case InjectedFaultKind::kFtBias: ft_bias_ += r.fault.value; break;
      case InjectedFaultKind::kFtSaturate:
        ft_saturation_ = std::min(ft_saturation_, r.fault.value);
        break;
      case InjectedFaultKind::kJointLimit: {
        // The joint moving fastest now may go no further the way it moves.
        RobotState now;
        cell_->read(now);
        int fastest = 0;
        for (int i = 1; i < now.joints.count; ++i)
          if (std::abs(now.joints.qd[static_cast<std::size_t>(i)]) >
              std::abs(now.joints.qd[static_cast<std::size_t>(fastest)]))
            fastest = i;
        const auto k = static_cast<std::size_t>(fastest);
        limit_joint_ = fastest;
        limit_q_ = now.joints.q[k];
        limit_direction_ = now.joints.qd[k] >= 0 ? 1.0 : -1.0;
        break;
      }
    }
    if (log_)
      log_(fmt::format("injected {} at t = {:.3f} s ({:.3f} s after the program began)",
                       injected_fault_name(r.fault.kind), t, t - program_start_));
  }
}

Wrench CellSource::faulted_reading(const Wrench& reading) noexcept {
  Wrench w = reading;
  w.vector[2] += ft_bias_;  // N, along the TCP's z
  for (int i = 0; i < 3; ++i)
    w.vector[i] = std::clamp(w.vector[i], -ft_saturation_, ft_saturation_);
  last_reading_ = w;
  return ft_frozen_ ? frozen_reading_ : w;
}

std::vector<FaultRecord> CellSource::fault_records() const {
  std::lock_guard lock(truth_mutex_);
  return faults_;
}

sim::CellTruth CellSource::truth() const {
  std::lock_guard lock(truth_mutex_);
  return truth_;
}

double CellSource::physics_time() const {
  std::lock_guard lock(truth_mutex_);
  return physics_time_;
}

}  // namespace smp::ursim
