#pragma once
// The clock the real-time runner paces its cycles by: now() and an absolute sleep, both in
// integer nanoseconds so that a deadline start + k period is exact (no rounding drift over a
// long run). MonotonicClock is the machine's CLOCK_MONOTONIC; a test substitutes a fake clock
// to drive the runner's overrun logic deterministically. Both calls are made from the cycle's
// thread and must not allocate, lock or throw.
#include <cstdint>

namespace smp {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t now() noexcept = 0;  // ns, monotonic, from an arbitrary origin
  // Returns at or after t (ns, now()'s scale); at once if t has passed.
  virtual void sleep_until(std::int64_t t) noexcept = 0;
};

// CLOCK_MONOTONIC; sleeps with clock_nanosleep(TIMER_ABSTIME), resumed after a signal.
class MonotonicClock final : public Clock {
 public:
  std::int64_t now() noexcept override;
  void sleep_until(std::int64_t t) noexcept override;
};

}  // namespace smp
