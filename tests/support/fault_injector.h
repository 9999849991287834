#pragma once
// FaultInjector: a SimulatedRobot between a world (the simulated cell, a recording) and the
// control cycle that corrupts what the cycle reads, for the supervisor's tests: NaN and +-Inf
// in one channel (the wrench's fx..tz, the pose's position, the twist), a dropout (the sensor's
// sample, seq and stamp included, stops changing: stale data), a frozen reading (the wrench
// repeats while seq and stamp advance), a spike (one sensor sample with a large value added),
// a step bias and a ramp bias drift. It also records every command written, so that a test can
// prove none was non-finite. Injections are set up before the run (add(), random()); read(),
// write() and advance() allocate nothing and never throw.
//
// Its clock is the number of advance() calls so far (`cycle`): the control cycle's k-th step
// reads at cycle k (its constructor's read too, at 0), as run_lockstep drives them.
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "smp/robot/robot_io.h"

namespace smp {

enum class InjectionKind : std::uint8_t {
  kNaN,       // the channel reads NaN
  kPosInf,    // +Inf
  kNegInf,    // -Inf
  kDropout,   // the whole wrench sample (seq, stamp, wrench) stops changing
  kFrozen,    // the wrench stops changing, seq and stamp still advance
  kSpike,     // one sensor sample (its seq) gets magnitude added on the channel
  kStepBias,  // magnitude (N, N m) added on the channel
  kRampBias,  // magnitude * (t - t_start) added (N/s, N m/s)
  kCount,
};
const char* injection_name(InjectionKind kind) noexcept;  // "nan", "dropout", ...

// The channels an injection can hit. The non-finite kinds take any; spikes and biases take the
// wrench's; dropout and frozen ignore it.
// clang-format off
enum class InjectionChannel : std::uint8_t {
  kFx, kFy, kFz, kTx, kTy, kTz,  // raw wrench, N and N m
  kX, kY, kZ,                    // task_T_tool position, m
  kVx, kVy, kVz, kWx, kWy, kWz,  // measured twist, m/s and rad/s
  kCount,
};
// clang-format on
const char* injection_channel_name(InjectionChannel channel) noexcept;  // "fx", "x", "vx", ...

struct Injection {
  InjectionKind kind = InjectionKind::kNaN;
  InjectionChannel channel = InjectionChannel::kFx;
  std::int64_t start = 0;      // the cycle it begins at
  std::int64_t duration = -1;  // cycles it lasts (-1: to the end; a spike lasts one sample)
  double magnitude = 0.0;      // spike and step: N or N m; ramp: N/s or N m/s
  // Filled in by the injector when the injection first changes a reading:
  std::int64_t started_cycle = -1;
  double started_t = std::numeric_limits<double>::quiet_NaN();  // s, the robot's clock then
};

class FaultInjector final : public SimulatedRobot {
 public:
  static constexpr std::size_t kCapacity = 16;  // injections at most

  // inner outlives the injector. command_log: how many written commands to keep (the counters
  // below count them all).
  explicit FaultInjector(SimulatedRobot& inner, std::size_t command_log = 0);

  // Setup. @throw std::length_error past kCapacity, std::invalid_argument for a channel the
  // kind does not take.
  void add(const Injection& injection);
  // One random injection, the same for the same seed: a kind, a channel it takes, a start in
  // [first, last], a duration (non-finite: 1-50 cycles; dropout and frozen: to the end; biases:
  // to the end) and a magnitude scaled by force_scale (N; torques by force_scale / 20 m).
  static Injection random(std::uint64_t seed, std::int64_t first, std::int64_t last,
                          double force_scale);

  void read(RobotState& state) noexcept override;
  void write(const Twist& v_ref_tool) noexcept override;
  void advance(double dt) noexcept override;

  std::int64_t cycle() const noexcept { return cycle_; }
  std::span<const Injection> injections() const noexcept { return {injections_.data(), count_}; }
  std::int64_t commands() const noexcept { return commands_; }               // writes so far
  std::int64_t non_finite_commands() const noexcept { return non_finite_; }  // of them, non-finite
  std::int64_t first_non_finite_cycle() const noexcept { return first_non_finite_; }  // -1: none
  std::span<const Twist> command_log() const noexcept { return log_; }  // the first ones written
  const Twist& last_command() const noexcept { return last_; }

 private:
  bool active(const Injection& j) const noexcept;
  void apply(std::size_t i, RobotState& s) noexcept;

  SimulatedRobot& inner_;
  std::array<Injection, kCapacity> injections_{};
  std::size_t count_ = 0;
  std::int64_t cycle_ = 0;
  bool have_read_ = false;
  WrenchSample previous_;                       // the last sample read out, as corrupted
  std::array<WrenchSample, kCapacity> held_{};  // per injection: dropout's sample, frozen's
                                                // wrench, a spike's seq; taken at its start
  std::int64_t commands_ = 0, non_finite_ = 0, first_non_finite_ = -1;
  std::vector<Twist> log_;  // reserved at construction
  std::size_t log_capacity_;
  Twist last_;
};

}  // namespace smp
