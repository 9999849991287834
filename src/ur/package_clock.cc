#include "smp/ur/package_clock.h"

#include <algorithm>

namespace smp::ur {

PackageClock::PackageClock(const std::atomic<std::uint64_t>& packages,
                           const std::atomic<std::int64_t>& arrival_ns, std::int64_t period_ns,
                           std::int64_t poll_ns) noexcept
    : packages_(packages),
      arrival_ns_(arrival_ns),
      period_ns_(std::max<std::int64_t>(period_ns, 1)),
      poll_ns_(std::max<std::int64_t>(poll_ns, 1)),
      seen_(packages.load(std::memory_order_acquire)) {}

void PackageClock::sleep_until(std::int64_t t) noexcept {
  const std::int64_t open = t - period_ns_ / 2, close = t + (period_ns_ - period_ns_ / 2);
  monotonic_.sleep_until(open);
  for (;;) {
    const std::uint64_t count = packages_.load(std::memory_order_acquire);
    if (count != seen_ && arrival_ns_.load(std::memory_order_relaxed) >= open) {
      seen_ = count;  // a package that arrived in the window
      ++by_package_;
      return;
    }
    const std::int64_t now = monotonic_.now();
    if (now >= close) {
      seen_ = count;
      ++by_window_;
      return;
    }
    monotonic_.sleep_until(std::min(now + poll_ns_, close));
  }
}

}  // namespace smp::ur
