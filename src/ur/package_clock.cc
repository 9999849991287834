#include "smp/ur/package_clock.h"

#include <algorithm>

namespace smp::ur {

void PhaseLock::track(std::int64_t error_ns) noexcept {
  std::int64_t e = error_ns % period_;  // into [-P/2, P/2)
  if (e >= period_ - period_ / 2) e -= period_;
  if (e < -(period_ / 2)) e += period_;
  offset_ += gain_ * static_cast<double>(e);
}

PackageClock::PackageClock(const std::atomic<std::uint64_t>& packages,
                           const std::atomic<std::int64_t>& arrival_ns, std::int64_t period_ns,
                           std::int64_t poll_ns) noexcept
    : packages_(packages),
      arrival_ns_(arrival_ns),
      period_ns_(std::max<std::int64_t>(period_ns, 1)),
      poll_ns_(std::max<std::int64_t>(poll_ns, 1)),
      seen_(packages.load(std::memory_order_acquire)),
      lock_(period_ns_, 0.05) {}  // about 20 packages to lock on

void PackageClock::sleep_until(std::int64_t t) noexcept {
  // The window on the monotonic clock: centred on t of this clock's time.
  const std::int64_t centre = t + lock_.offset_ns();
  const std::int64_t open = centre - period_ns_ / 2, close = centre + (period_ns_ - period_ns_ / 2);
  monotonic_.sleep_until(open);
  for (;;) {
    const std::uint64_t count = packages_.load(std::memory_order_acquire);
    const std::int64_t arrived = arrival_ns_.load(std::memory_order_relaxed);
    if (count != seen_ && arrived >= open) {  // a package that arrived in the window
      seen_ = count;
      ++by_package_;
      lock_.track(arrived - centre);
      return;
    }
    const std::int64_t now = monotonic_.now();
    if (now >= close) {
      if (count != seen_) lock_.track(arrived - centre);  // one from before the window
      seen_ = count;
      ++by_window_;
      return;
    }
    monotonic_.sleep_until(std::min(now + poll_ns_, close));
  }
}

}  // namespace smp::ur
