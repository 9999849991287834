// The cycle released by the controller's state packages (ur/package_clock.h): never before its
// window opens, at once on a package inside it, at the window's end without one, and one
// release per package (a package already used does not release the next cycle). The checks
// are of order (what happened before what), not of speed.
#include "smp/ur/package_clock.h"

#include <gtest/gtest.h>

#include <thread>

#include "support/alloc_counter.h"

namespace smp::ur {
namespace {

constexpr std::int64_t kPeriod = 2'000'000;  // ns

TEST(PackageClock, WithoutAPackageTheCycleIsReleasedAtItsWindowsEnd) {
  std::atomic<std::uint64_t> packages{0};
  PackageClock clock(packages, kPeriod);
  const std::int64_t t = clock.now() + 3 * kPeriod;
  {
    const smp::test::AllocationScope scope;  // the cycle's thread waits in it
    clock.sleep_until(t);
    EXPECT_EQ(scope.allocations(), 0u);
  }
  EXPECT_GE(clock.now(), t + kPeriod / 2);
  EXPECT_EQ(clock.by_window(), 1u);
  EXPECT_EQ(clock.by_package(), 0u);
}

TEST(PackageClock, APackageInTheWindowReleasesTheCycleNotBeforeItCame) {
  std::atomic<std::uint64_t> packages{0};
  PackageClock clock(packages, kPeriod);
  const std::int64_t t = clock.now() + 5 * kPeriod;
  std::atomic<std::int64_t> sent{0};
  std::thread controller([&] {
    MonotonicClock c;
    c.sleep_until(t + kPeriod / 4);  // inside [t - P/2, t + P/2)
    sent.store(c.now());
    packages.fetch_add(1, std::memory_order_release);
  });
  clock.sleep_until(t);
  const std::int64_t released = clock.now();
  controller.join();
  EXPECT_EQ(clock.by_package(), 1u);
  EXPECT_EQ(clock.by_window(), 0u);
  EXPECT_GE(released, sent.load());
}

TEST(PackageClock, APackageFromBeforeTheWindowWaitsForItToOpenAndCountsOnce) {
  std::atomic<std::uint64_t> packages{0};
  PackageClock clock(packages, kPeriod);
  packages.fetch_add(1);  // arrived early, unused
  const std::int64_t t = clock.now() + 4 * kPeriod;
  clock.sleep_until(t);
  EXPECT_GE(clock.now(), t - kPeriod / 2);  // not before the window opens
  EXPECT_EQ(clock.by_package(), 1u);
  // The next cycle: the package is used, none came: released at its window's end.
  clock.sleep_until(t + kPeriod);
  EXPECT_GE(clock.now(), t + kPeriod + kPeriod / 2);
  EXPECT_EQ(clock.by_window(), 1u);
}

}  // namespace
}  // namespace smp::ur
