#include "smp/control/cycle.h"

#include <cmath>

namespace smp {

const char* phase_name(CyclePhase phase) noexcept {
  switch (phase) {
    case CyclePhase::kSettling: return "settling";
    case CyclePhase::kRunning: return "running";
    case CyclePhase::kFinished: return "finished";
    case CyclePhase::kFaulted: return "faulted";
  }
  return "?";
}

ControlCycle::ControlCycle(RobotIo& robot, skill::SensingChain& sensing, skill::SkillMachine& skill,
                           double max_settle, const SupervisorLimits& limits)
    : robot_(robot),
      sensing_(sensing),
      skill_(skill),
      dt_(skill.definition().control_period),
      supervisor_(limits, dt_),
      max_settle_cycles_(static_cast<std::int64_t>(std::ceil(max_settle / dt_))) {
  Signals& bus = skill_.bus();
  robot_.read(state_);
  bus.task_T_tool = state_.task_T_tool;
  bus.twist = state_.twist;
  sensing_.reset(bus);
}

void ControlCycle::step() noexcept {
  stepped_ = false;
  robot_.read(state_);
  Signals& bus = skill_.bus();
  bus.task_T_tool = state_.task_T_tool;
  bus.twist = state_.twist;
  bus.wrench = sensing_.step(state_.wrench.wrench, bus);
  if (!supervisor_.sense(state_, bus.wrench, cycles_)) phase_ = CyclePhase::kFaulted;

  if (phase_ == CyclePhase::kSettling && (sensing_.ready() || cycles_ >= max_settle_cycles_)) {
    phase_ = CyclePhase::kRunning;
    start_time_ = time();
    started_ = true;
    bus.cycle = 0;
    bus.t = 0.0;
    skill_.start();
  }
  if (phase_ == CyclePhase::kRunning) {
    bus.cycle = skill_cycles_;
    bus.t = static_cast<double>(skill_cycles_) * dt_;
    skill_.step();
    stepped_ = true;
    ++skill_cycles_;
    written_ = supervisor_.command(skill_.reference());
    if (skill_.finished()) phase_ = CyclePhase::kFinished;
  } else {
    written_ = supervisor_.command(Twist::Zero());  // settling, finished or faulted: hold still
  }
  if (supervisor_.faulted()) phase_ = CyclePhase::kFaulted;
  robot_.write(written_);
  ++cycles_;
}

}  // namespace smp
