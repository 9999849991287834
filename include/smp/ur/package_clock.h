#pragma once
// The real-time runner's clock on a UR arm: each cycle is released by the controller's state
// package rather than by the computer's own 2 ms clock, so that the command answers the newest
// state at once (without it the two 2 ms clocks' phase adds up to a period between state and
// command). The runner's release t of cycle k has a window [t - P/2, t + P/2) of the period P:
// sleep_until(t) returns when a package arrives in the window, else at the window's end. A
// package that arrived before the window opened (after the last release: two in one window)
// does not release the cycle: were it to, every later cycle would run on the package before
// the newest, a period late. So a late or lost package costs no more than half a period, and a
// package never releases two cycles. The driver's state thread counts the packages and stamps
// the newest one's arrival (UrRobot::package_counter(), package_arrival_ns(): steady clock,
// which is CLOCK_MONOTONIC, the runner's); the clock polls them every poll_ns with absolute
// sleeps: no lock, allocation or system call besides the sleep.
// The windows are phase-locked to the packages (PhaseLock): the clock's time is the monotonic
// clock less an offset that follows the packages' arrival, so that they come mid-window; were
// the windows fixed, packages that arrive near a window's edge would fall on either side of it
// at random (measured: 28,654 of 90,001 cycles released at a window's end), and the drift
// between the controller's clock and this computer's would carry them across it.
#include <atomic>
#include <cstdint>

#include "smp/control/clock.h"

namespace smp::ur {

// A first-order phase lock: each package's arrival error from the window's centre, taken into
// [-P/2, P/2) (a package belongs to the nearest centre), moves the offset by gain times it. The
// offset is not wrapped: it follows a drift for as long as it goes on. Pure arithmetic.
class PhaseLock {
 public:
  PhaseLock(std::int64_t period_ns, double gain) noexcept : period_(period_ns), gain_(gain) {}
  void track(std::int64_t error_ns) noexcept;  // a package arrived this long after the centre
  std::int64_t offset_ns() const noexcept { return static_cast<std::int64_t>(offset_); }

 private:
  std::int64_t period_;
  double gain_;
  double offset_ = 0.0;  // ns
};

class PackageClock final : public Clock {
 public:
  // packages: the count of state packages received, arrival_ns when the newest arrived (ns,
  // CLOCK_MONOTONIC; both outlive the clock, the arrival stored before the count is bumped);
  // period_ns the controller's period (> 0); poll_ns how often they are looked at (> 0).
  PackageClock(const std::atomic<std::uint64_t>& packages,
               const std::atomic<std::int64_t>& arrival_ns, std::int64_t period_ns,
               std::int64_t poll_ns = 50'000) noexcept;

  // ns: the monotonic clock less the phase lock's offset.
  std::int64_t now() noexcept override { return monotonic_.now() - lock_.offset_ns(); }
  void sleep_until(std::int64_t t) noexcept override;

  std::uint64_t by_package() const noexcept { return by_package_; }  // releases on a package
  std::uint64_t by_window() const noexcept { return by_window_; }    // ... at a window's end
  std::int64_t offset_ns() const noexcept { return lock_.offset_ns(); }

 private:
  MonotonicClock monotonic_;
  const std::atomic<std::uint64_t>& packages_;
  const std::atomic<std::int64_t>& arrival_ns_;
  std::int64_t period_ns_, poll_ns_;
  std::uint64_t seen_;  // the count at the last release
  PhaseLock lock_;
  std::uint64_t by_package_ = 0, by_window_ = 0;
};

}  // namespace smp::ur
