#pragma once
// The real-time runner's clock on a UR arm: each cycle is released by the controller's state
// package rather than by the computer's own 2 ms clock, so that the command answers the newest
// state at once (without it the two 2 ms clocks' phase adds up to a period between state and
// command). The runner's release t of cycle k has a window [t - P/2, t + P/2) of the period P:
// sleep_until(t) returns when a package arrives in it (or has arrived since the last release
// and the window is open), else at the window's end, so that a late or lost package costs no
// more than half a period and never two cycles one package. The packages are counted by the
// driver's state thread (UrRobot::packages()); the clock polls that count every poll_ns with
// absolute sleeps: no lock, allocation or system call besides the sleep. Drift between the two
// clocks moves the packages through the windows: now and then a window holds none (its cycle
// reads a repeated state) or two.
#include <atomic>
#include <cstdint>

#include "smp/control/clock.h"

namespace smp::ur {

class PackageClock final : public Clock {
 public:
  // packages: the count of state packages received (outlives the clock); period_ns the
  // controller's period (> 0); poll_ns how often the count is looked at while waiting (> 0).
  PackageClock(const std::atomic<std::uint64_t>& packages, std::int64_t period_ns,
               std::int64_t poll_ns = 50'000) noexcept;

  std::int64_t now() noexcept override { return monotonic_.now(); }
  void sleep_until(std::int64_t t) noexcept override;

  std::uint64_t by_package() const noexcept { return by_package_; }  // releases on a package
  std::uint64_t by_window() const noexcept { return by_window_; }    // ... at a window's end

 private:
  MonotonicClock monotonic_;
  const std::atomic<std::uint64_t>& packages_;
  std::int64_t period_ns_, poll_ns_;
  std::uint64_t seen_;  // the count at the last release
  std::uint64_t by_package_ = 0, by_window_ = 0;
};

}  // namespace smp::ur
