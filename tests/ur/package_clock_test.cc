// The cycle released by the controller's state packages (ur/package_clock.h): never before its
// window opens, at once on a package that arrives inside it, at the window's end without one;
// a package that arrived before the window opened does not release it (it would lock every
// later cycle a package behind), and no package releases two cycles. The checks are of order
// (what happened before what), not of speed.
#include "smp/ur/package_clock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "support/alloc_counter.h"

namespace smp::ur {
namespace {

// ns: a controller's 2 ms for the arithmetic; the tests with threads stretch it to 20 ms, so
// that a thread woken a few milliseconds late on a loaded machine still comes in its window.
constexpr std::int64_t kPeriod = 2'000'000;
constexpr std::int64_t kSlowPeriod = 20'000'000;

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
  EXPECT_GE(clock.now(), t + kPeriod / 2);  // no package: the offset stays 0
  EXPECT_EQ(clock.offset_ns(), 0);
  EXPECT_EQ(clock.by_window(), 1u);
  EXPECT_EQ(clock.by_package(), 0u);
}

TEST(PackageClock, APackageInTheWindowReleasesTheCycleNotBeforeItCame) {
  Packages p;
  PackageClock clock(p.count, p.arrival, kSlowPeriod);
  const std::int64_t t = clock.now() + 5 * kSlowPeriod;
  std::atomic<std::int64_t> sent{0};
  std::thread controller([&] {
    MonotonicClock c;
    c.sleep_until(t + kSlowPeriod / 4);  // inside [t - P/2, t + P/2)
    sent.store(c.now());
    p.arrive(c);
  });
  clock.sleep_until(t);
  const std::int64_t released = MonotonicClock().now();
  controller.join();
  EXPECT_EQ(clock.by_package(), 1u);
  EXPECT_EQ(clock.by_window(), 0u);
  EXPECT_GE(released, sent.load());
}

TEST(PackageClock, APackageFromBeforeTheWindowDoesNotReleaseIt) {
  Packages p;
  PackageClock clock(p.count, p.arrival, kSlowPeriod);
  MonotonicClock c;
  p.arrive(c);  // arrived before the window opened, unused
  const std::int64_t t = clock.now() + 4 * kSlowPeriod;
  // The next cycle's package, on its way.
  std::thread controller([&] {
    MonotonicClock d;
    d.sleep_until(t + kSlowPeriod + kSlowPeriod / 4);
    p.arrive(d);
  });
  clock.sleep_until(t);
  EXPECT_GE(clock.now(), t + kSlowPeriod / 2);  // held to the window's end
  EXPECT_EQ(clock.by_window(), 1u);
  // The next cycle: that package is used; the one arriving in its window releases it.
  clock.sleep_until(t + kSlowPeriod);
  controller.join();
  EXPECT_EQ(clock.by_package(), 1u);
  EXPECT_GE(MonotonicClock().now(), t + kSlowPeriod + kSlowPeriod / 4);
}

// The phase lock, in closed loop with packages that arrive phi after the window's centre: the
// offset goes to phi as 1 - (1 - g)^n; an error past half a period is the next centre's.
TEST(PhaseLock, LocksOntoAConstantPhase) {
  PhaseLock lock(kPeriod, 0.05);
  const std::int64_t phi = 900'000;  // ns: 0.45 P, near the window's edge
  for (int n = 1; n <= 100; ++n) {
    lock.track(phi - lock.offset_ns());
    EXPECT_NEAR(static_cast<double>(lock.offset_ns()), phi * (1.0 - std::pow(0.95, n)), n + 1.0)
        << n;  // ns: the offset is kept in whole nanoseconds
  }
  PhaseLock other(kPeriod, 0.5);
  other.track(1'200'000);  // 0.6 P after a centre is 0.4 P before the next
  EXPECT_EQ(other.offset_ns(), -400'000);
  other.track(-1'000'000);  // -P/2 stays
  EXPECT_EQ(other.offset_ns(), -900'000);
}

// A controller clock 100 ppm slow: each package 200 ns later than the one before. The lock
// follows it without a jump when the offset passes half a period, a steady error drift / gain.
TEST(PhaseLock, FollowsADriftPastHalfAPeriod) {
  PhaseLock lock(kPeriod, 0.05);
  std::int64_t arrival = 0, error = 0;  // ns, after the first centre
  for (int n = 1; n <= 100000; ++n) {
    arrival += 200;
    error = arrival - lock.offset_ns();
    const std::int64_t before = lock.offset_ns();
    lock.track(error);
    ASSERT_LT(std::abs(lock.offset_ns() - before), 1000) << n;  // never a jump
  }
  EXPECT_EQ(arrival, 10 * kPeriod);  // 20 ms of drift, followed to within the steady error
  // The offset moves 200 ns a package: g e = 200 ns before the update, e - 200 ns after it.
  EXPECT_NEAR(static_cast<double>(lock.offset_ns()), arrival - (200.0 / 0.05 - 200.0), 2.0);
  EXPECT_NEAR(static_cast<double>(error), 200.0 / 0.05, 100.0);  // 4 us behind
}

}  // namespace
}  // namespace smp::ur
