// The cycle released by the controller's state packages (ur/package_clock.h): never before its
// window opens, at once on a package that arrives inside it, at the window's end without one;
// a package that arrived before the window opened does not release it (it would lock every
// later cycle a package behind), and no package releases two cycles. The checks are of order
// (what happened before what), not of speed.
#include "smp/ur/package_clock.h"

#include <gtest/gtest.h>

#include <thread>

#include "support/alloc_counter.h"

namespace smp::ur {
namespace {

constexpr std::int64_t kPeriod = 2'000'000;  // ns

// The driver's side: a package arrives now (its arrival stamped before the count).
struct Packages {
  void arrive(MonotonicClock& clock) {
    arrival.store(clock.now(), std::memory_order_relaxed);
    count.fetch_add(1, std::memory_order_release);
  }
  std::atomic<std::uint64_t> count{0};
  std::atomic<std::int64_t> arrival{0};
};

TEST(PackageClock, WithoutAPackageTheCycleIsReleasedAtItsWindowsEnd) {
  Packages p;
  PackageClock clock(p.count, p.arrival, kPeriod);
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
  Packages p;
  PackageClock clock(p.count, p.arrival, kPeriod);
  const std::int64_t t = clock.now() + 5 * kPeriod;
  std::atomic<std::int64_t> sent{0};
  std::thread controller([&] {
    MonotonicClock c;
    c.sleep_until(t + kPeriod / 4);  // inside [t - P/2, t + P/2)
    sent.store(c.now());
    p.arrive(c);
  });
  clock.sleep_until(t);
  const std::int64_t released = clock.now();
  controller.join();
  EXPECT_EQ(clock.by_package(), 1u);
  EXPECT_EQ(clock.by_window(), 0u);
  EXPECT_GE(released, sent.load());
}

TEST(PackageClock, APackageFromBeforeTheWindowDoesNotReleaseIt) {
  Packages p;
  PackageClock clock(p.count, p.arrival, kPeriod);
  MonotonicClock c;
  p.arrive(c);  // arrived before the window opened, unused
  const std::int64_t t = clock.now() + 4 * kPeriod;
  clock.sleep_until(t);
  EXPECT_GE(clock.now(), t + kPeriod / 2);  // held to the window's end
  EXPECT_EQ(clock.by_window(), 1u);
  // The next cycle: that package is used; one arriving in its window releases it.
  std::thread controller([&] {
    MonotonicClock d;
    d.sleep_until(t + kPeriod + kPeriod / 4);
    p.arrive(d);
  });
  clock.sleep_until(t + kPeriod);
  controller.join();
  EXPECT_EQ(clock.by_package(), 1u);
  EXPECT_GE(clock.now(), t + kPeriod + kPeriod / 4);
}

}  // namespace
}  // namespace smp::ur
