#include "smp/ursim/controller.h"

#include <chrono>
#include <cmath>

#include "smp/control/fifo_thread.h"

namespace smp::ursim {
namespace {

using Clock = std::chrono::steady_clock;

std::int32_t joint_mode_of(RobotMode mode) noexcept {
  switch (mode) {
    case RobotMode::kRunning: return static_cast<std::int32_t>(JointMode::kRunning);
    case RobotMode::kIdle: return static_cast<std::int32_t>(JointMode::kIdle);
    case RobotMode::kPowerOn:
    case RobotMode::kBooting: return static_cast<std::int32_t>(JointMode::kBooting);
    default: return static_cast<std::int32_t>(JointMode::kPowerOff);
  }
}

// What RTDE clients wrote, as the controller shows it: the input registers, the speed slider,
// the digital and analog outputs.
void echo_inputs(const ControllerInputs& in, ControllerState& s) noexcept {
  s.input_bit_registers = in.bit_registers_low;
  s.input_bit_registers_high = in.bit_registers_high;
  s.input_int_registers = in.int_registers;
  s.input_double_registers = in.double_registers;
  s.target_speed_fraction = in.speed_slider_fraction;
  s.actual_digital_output_bits = std::uint64_t{in.standard_digital_outputs} |
                                 std::uint64_t{in.configurable_digital_outputs} << 8 |
                                 std::uint64_t{in.tool_digital_outputs & 0x3u} << 16;
  s.analog_io_types = (s.analog_io_types & 0x3u) | (in.standard_analog_output_type & 0x3u) << 2;
  s.standard_analog_output0 = in.standard_analog_output_0;
  s.standard_analog_output1 = in.standard_analog_output_1;
}

}  // namespace

Controller::Controller(StateSource& source, ControllerConfig config)
    : source_(source), config_(config) {
  if (config_.powered_on) mode_ = config_.brakes_released ? RobotMode::kRunning : RobotMode::kIdle;
  mode_target_ = mode_;
  time_ = config_.uptime;
  published_.timestamp = config_.uptime;
  thread_ = std::thread([this] { run(); });
  fifo_refused_ = run_at_fifo(thread_, config_.fifo_priority);
}

Controller::~Controller() {
  stop_ = true;
  cycle_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

// One cycle per period of the wall clock, the controller time a whole number of periods since
// the start. A late cycle skips the periods it missed, as the controller skips packages.
void Controller::run() noexcept {
  const auto start = Clock::now();
  const auto period = std::chrono::duration<double>(kControllerPeriod);
  std::uint64_t n = 0;
  ControllerState state;
  ControllerInputs inputs;
  while (!stop_) {
    const double t = config_.uptime + static_cast<double>(n) * kControllerPeriod;
    {
      std::lock_guard lock(inputs_mutex_);
      inputs = inputs_;
    }
    fill_modes(t, state);
    echo_inputs(inputs, state);
    source_.sample(t, inputs, state);
    if (state.safety_mode == static_cast<std::int32_t>(SafetyMode::kProtectiveStop)) {
      std::lock_guard lock(mode_mutex_);
      protective_stop_ = true;
    }
    {
      std::lock_guard lock(state_mutex_);
      published_ = state;
      cycle_ = n + 1;  // the period's number (from 1): a skipped period shows as a gap
    }
    time_ = t;
    cycle_cv_.notify_all();

    ++n;
    const auto deadline = start + std::chrono::duration_cast<Clock::duration>(period * n);
    const auto now = Clock::now();
    if (now > deadline + period) {  // missed whole periods: skip them
      n = static_cast<std::uint64_t>(
          std::floor(std::chrono::duration<double>(now - start).count() / kControllerPeriod));
      continue;
    }
    std::this_thread::sleep_until(deadline);
  }
}

void Controller::fill_modes(double t, ControllerState& state) noexcept {
  RobotMode mode;
  bool stopped, estop;
  RuntimeState runtime;
  {
    std::lock_guard lock(mode_mutex_);
    if (mode_ != mode_target_ && t >= transition_at_) {
      // Powering on ends in IDLE; then a pending brake release takes its own time.
      if (mode_ == RobotMode::kPowerOn && mode_target_ == RobotMode::kRunning) {
        mode_ = RobotMode::kIdle;
        transition_at_ = t + config_.brake_release_time;
      } else {
        mode_ = mode_target_;
      }
    }
    if (mode_ != RobotMode::kRunning && program_.state != RuntimeState::kStopped) {
      program_.state = RuntimeState::kStopped;  // no power, no program
    }
    mode = mode_;
    stopped = protective_stop_;
    estop = emergency_stop_;
    runtime = program_.state;
  }
  const SafetyMode safety = estop     ? SafetyMode::kRobotEmergencyStop
                            : stopped ? SafetyMode::kProtectiveStop
                                      : SafetyMode::kNormal;
  const bool powered = mode == RobotMode::kPowerOn || mode == RobotMode::kIdle ||
                       mode == RobotMode::kRunning || mode == RobotMode::kBackdrive;
  state.timestamp = t;
  state.robot_mode = static_cast<std::int32_t>(mode);
  state.joint_mode.fill(joint_mode_of(mode));
  state.safety_mode = static_cast<std::int32_t>(safety);
  state.safety_status = static_cast<std::int32_t>(safety);
  // UR's safety status bits (RTDE guide): 0 normal, 2 protective stopped, 6 robot emergency
  // stopped, 7 emergency stopped. (Bit 10, "stopped due to safety", is left clear: the guide
  // does not say which stops set it.)
  state.safety_status_bits = estop     ? (1u << 6 | 1u << 7)
                             : stopped ? (1u << 2)
                                       : (1u << 0);
  state.runtime_state = static_cast<std::uint32_t>(runtime);
  state.robot_status_bits = (powered ? 1u : 0u) | (runtime == RuntimeState::kPlaying ? 2u : 0u);
  state.actual_robot_voltage = powered ? 48.0 : 0.0;
}

std::uint64_t Controller::wait_cycle(std::uint64_t after_cycle, double timeout_s,
                                     ControllerState& state) noexcept {
  std::unique_lock lock(state_mutex_);
  const bool got = cycle_cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                                      [&] { return cycle_ > after_cycle || stop_; });
  if (!got || cycle_ <= after_cycle) return after_cycle;
  state = published_;
  return cycle_;
}

std::uint64_t Controller::latest(ControllerState& state) const noexcept {
  std::lock_guard lock(state_mutex_);
  state = published_;
  return cycle_;
}

double Controller::time() const noexcept { return time_; }

bool Controller::power_on() noexcept {
  std::lock_guard lock(mode_mutex_);
  if (emergency_stop_) return false;  // the emergency stop holds the power off
  if (mode_ != RobotMode::kPowerOff) return mode_target_ != RobotMode::kPowerOff;
  mode_ = RobotMode::kPowerOn;
  mode_target_ = RobotMode::kIdle;
  transition_at_ = time_ + config_.power_on_time;
  return true;
}

bool Controller::power_off() noexcept {
  std::lock_guard lock(mode_mutex_);
  mode_ = RobotMode::kPowerOff;
  mode_target_ = RobotMode::kPowerOff;
  program_.state = RuntimeState::kStopped;
  return true;
}

bool Controller::brake_release() noexcept {
  std::lock_guard lock(mode_mutex_);
  if (mode_ == RobotMode::kRunning) return true;
  if (mode_ == RobotMode::kIdle) {
    mode_target_ = RobotMode::kRunning;
    transition_at_ = time_ + config_.brake_release_time;
    return true;
  }
  if (mode_ == RobotMode::kPowerOn) {  // released once powered on
    mode_target_ = RobotMode::kRunning;
    return true;
  }
  return false;
}

bool Controller::unlock_protective_stop() noexcept {
  std::lock_guard lock(mode_mutex_);
  const bool was = protective_stop_;
  protective_stop_ = false;
  return was;
}

void Controller::protective_stop() noexcept {
  std::lock_guard lock(mode_mutex_);
  protective_stop_ = true;
}

void Controller::emergency_stop() noexcept {
  std::lock_guard lock(mode_mutex_);
  emergency_stop_ = true;
  mode_ = RobotMode::kPowerOff;
  mode_target_ = RobotMode::kPowerOff;
  program_.state = RuntimeState::kStopped;
}

RobotMode Controller::robot_mode() const noexcept {
  ControllerState state;
  latest(state);
  return static_cast<RobotMode>(state.robot_mode);
}

SafetyMode Controller::safety_mode() const noexcept {
  std::lock_guard lock(mode_mutex_);
  return emergency_stop_    ? SafetyMode::kRobotEmergencyStop
         : protective_stop_ ? SafetyMode::kProtectiveStop
                            : SafetyMode::kNormal;
}

void Controller::load_program(const std::string& name) {
  std::lock_guard lock(mode_mutex_);
  program_.loaded = name;
  program_.state = RuntimeState::kStopped;
}

bool Controller::play() noexcept {
  std::lock_guard lock(mode_mutex_);
  if (program_.loaded.empty() || mode_ != RobotMode::kRunning || protective_stop_ ||
      emergency_stop_)
    return false;
  program_.state = RuntimeState::kPlaying;
  return true;
}

bool Controller::pause() noexcept {
  std::lock_guard lock(mode_mutex_);
  if (program_.state != RuntimeState::kPlaying) return false;
  program_.state = RuntimeState::kPaused;
  return true;
}

bool Controller::stop() noexcept {
  std::lock_guard lock(mode_mutex_);
  const bool was = program_.state != RuntimeState::kStopped;
  program_.state = RuntimeState::kStopped;
  return was;
}

ProgramStatus Controller::program() const {
  std::lock_guard lock(mode_mutex_);
  return program_;
}

ControllerInputs Controller::inputs() const noexcept {
  std::lock_guard lock(inputs_mutex_);
  return inputs_;
}

}  // namespace smp::ursim
