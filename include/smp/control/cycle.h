#pragma once
// One control cycle, data flowing one way (docs/architecture.md):
//   RobotIo::read -> sensing chain -> skill machine (primitives, transitions, accommodation)
//   -> supervisor -> RobotIo::write(v_ref as limited, or zero)
// Before the skill starts, the cycle holds the robot still until the sensing chain is ready (a
// tare needs the tool still); then it starts the skill. The supervisor (control/supervisor.h)
// checks every cycle's sensing, settling included, before the skill steps, and the command
// after it: on a fault the skill does not step, zero is written in that same cycle and on every
// later one, and the phase is kFaulted. step() is noexcept and allocation-free.
#include <cstdint>

#include "smp/control/supervisor.h"
#include "smp/robot/robot_io.h"
#include "smp/skill/machine.h"
#include "smp/skill/sensing_chain.h"

namespace smp {

enum class CyclePhase {
  kSettling,  // holding still until the sensing chain is ready
  kRunning,   // the skill steps
  kFinished,  // the skill reached a final state
  kFaulted,   // the supervisor stopped the robot (supervisor().fault() says why)
};
const char* phase_name(CyclePhase phase) noexcept;  // "settling", ...; static storage

// s: how long a cycle holds still for the tare before it starts the skill anyway.
inline constexpr double kDefaultMaxSettle = 2.0;

class ControlCycle {
 public:
  // All three outlive the cycle. max_settle: s, how long the tare may take before the skill
  // starts anyway (its bias then stays unknown; `tared` in the trace says so). limits: the
  // supervisor's (@throw std::invalid_argument if one is bad).
  ControlCycle(RobotIo& robot, skill::SensingChain& sensing, skill::SkillMachine& skill,
               double max_settle = kDefaultMaxSettle,
               const SupervisorLimits& limits = SupervisorLimits());

  void step() noexcept;

  CyclePhase phase() const noexcept { return phase_; }
  std::int64_t cycles() const noexcept { return cycles_; }  // since construction
  double time() const noexcept { return static_cast<double>(cycles_) * dt_; }  // s
  double skill_start_time() const noexcept { return start_time_; }  // s, when the skill started
  bool skill_started() const noexcept { return started_; }
  bool skill_stepped() const noexcept { return stepped_; }  // the skill stepped this cycle
  const RobotState& robot_state() const noexcept { return state_; }
  const Twist& written() const noexcept { return written_; }  // the command sent this cycle
  bool ended() const noexcept {
    return phase_ == CyclePhase::kFinished || phase_ == CyclePhase::kFaulted;
  }
  const Supervisor& supervisor() const noexcept { return supervisor_; }
  const skill::SkillMachine& skill() const noexcept { return skill_; }
  const skill::SensingChain& sensing() const noexcept { return sensing_; }

 private:
  RobotIo& robot_;
  skill::SensingChain& sensing_;
  skill::SkillMachine& skill_;
  double dt_;
  Supervisor supervisor_;
  std::int64_t max_settle_cycles_;
  CyclePhase phase_ = CyclePhase::kSettling;
  std::int64_t cycles_ = 0;
  std::int64_t skill_cycles_ = 0;
  double start_time_ = 0.0;
  bool started_ = false;
  bool stepped_ = false;
  RobotState state_;
  Twist written_;
};

}  // namespace smp
