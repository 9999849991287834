#include "smp/control/realtime_runner.h"

#include <fmt/format.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "smp/control/fifo_thread.h"

namespace smp {
namespace {

// A sanitizer's shadow memory is terabytes of reserved address space: mlockall would try to
// fault it all in. Such a build does not lock.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

constexpr int kMaxPriority = 99;                    // SCHED_FIFO's range is 1-99 on Linux
constexpr std::size_t kStackPrefault = 128 * 1024;  // bytes of stack touched before the loop

// Touches the stack the loop will use, so that with memory locked its pages are resident
// before the first cycle rather than faulted in during one.
[[gnu::noinline]] void prefault_stack() noexcept {
  unsigned char stack[kStackPrefault];
  std::memset(stack, 0, sizeof stack);
  asm volatile("" : : "r"(stack) : "memory");  // the writes stay
}

// Starts fn(arg) with every signal blocked (handlers run on the caller's threads), at SCHED_FIFO
// `priority` when it is above 0. Returns 0, or the error of the SCHED_FIFO attempt, the thread
// then started at normal priority. @throw std::system_error if no thread starts.
int start_thread(pthread_t& thread, void* (*fn)(void*), void* arg, int priority) {
  sigset_t all, old;
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, &old);
  int fifo_error = -1;
  if (priority > 0) {
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    sched_param param{};
    param.sched_priority = priority;
    pthread_attr_setinheritsched(&attr, PTHREAD_EXPLICIT_SCHED);
    pthread_attr_setschedpolicy(&attr, SCHED_FIFO);
    pthread_attr_setschedparam(&attr, &param);
    fifo_error = pthread_create(&thread, &attr, fn, arg);
    pthread_attr_destroy(&attr);
  }
  int error = 0;
  if (fifo_error != 0) error = pthread_create(&thread, nullptr, fn, arg);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (error != 0) throw std::system_error(error, std::generic_category(), "starting a thread");
  return std::max(fifo_error, 0);
}

std::string fifo_refused(int priority, int error) {
  return fifo_refused_text(priority, error,
                           "the cycle runs at normal priority, its wake-ups at the mercy of the "
                           "machine's load");
}

const char* options_error(const RealtimeOptions& o, double period) {
  if (o.priority < 0 || o.priority > kMaxPriority) return "priority outside 0-99";
  if (!(o.watchdog_timeout > period)) return "watchdog_timeout not above one control period";
  if (!(o.max_time > 0.0)) return "max_time not above 0";
  if (o.max_cycles < 0) return "max_cycles negative";
  return nullptr;
}

}  // namespace

RealtimeRunner::RealtimeRunner(ControlCycle& cycle, Haltable& robot, Options options)
    : cycle_(cycle),
      robot_(robot),
      options_(std::move(options)),
      clock_(options_.clock != nullptr ? options_.clock : &monotonic_),
      period_ns_(std::llround(cycle.skill().definition().control_period * 1e9)) {
  if (period_ns_ <= 0) throw std::invalid_argument("RealtimeRunner: control period not above 0");
  if (const char* e = options_error(options_, period()))
    throw std::invalid_argument(fmt::format("RealtimeRunner: {}", e));

  if (options_.lock_memory && kSanitized) {
    warnings_.push_back(
        "memory not locked: a sanitizer build (its shadow memory cannot be locked)");
  } else if (options_.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      memory_locked_ = true;
    } else {
      warnings_.push_back(fmt::format(
          "memory locking refused (mlockall: {}): a page fault may stall a cycle; grant "
          "CAP_IPC_LOCK or a memlock limit (/etc/security/limits.conf: '<user> - memlock "
          "unlimited')",
          std::strerror(errno)));
    }
  }
  if (options_.priority > 0) {  // a thread that only starts tells whether SCHED_FIFO is granted
    pthread_t probe;
    const int error = start_thread(
        probe, [](void*) -> void* { return nullptr; }, nullptr, options_.priority);
    pthread_join(probe, nullptr);
    realtime_scheduling_ = error == 0;
    if (error != 0) warnings_.push_back(fifo_refused(options_.priority, error));
  }
}

RealtimeRunner::~RealtimeRunner() {
  if (memory_locked_) munlockall();
}

RealtimeResult RealtimeRunner::run() {
  if (ran_) throw std::logic_error("RealtimeRunner::run: a runner runs once");
  ran_ = true;
  const auto start = std::chrono::steady_clock::now();
  pthread_t watchdog, loop;
  const int fifo = realtime_scheduling_ ? options_.priority : 0;
  start_thread(
      watchdog,
      [](void* self) -> void* {
        static_cast<RealtimeRunner*>(self)->watch();
        return nullptr;
      },
      this, fifo > 0 ? std::min(fifo + 1, kMaxPriority) : 0);
  int fifo_error = 0;
  try {
    fifo_error = start_thread(
        loop,
        [](void* self) -> void* {
          static_cast<RealtimeRunner*>(self)->loop();
          return nullptr;
        },
        this, fifo);
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(watch_mutex_);
      loop_done_ = true;
    }
    watch_wake_.notify_one();
    pthread_join(watchdog, nullptr);
    throw;
  }
  pthread_join(loop, nullptr);
  pthread_join(watchdog, nullptr);  // the loop's end woke it
  if (fifo_error != 0) {            // granted to the probe, refused now
    realtime_scheduling_ = false;
    warnings_.push_back(fifo_refused(options_.priority, fifo_error));
  }
  RealtimeResult& r = result_;
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.finished = cycle_.phase() == CyclePhase::kFinished;
  r.faulted = cycle_.phase() == CyclePhase::kFaulted;
  r.realtime_scheduling = realtime_scheduling_;
  r.memory_locked = memory_locked_;
  r.warnings = warnings_;
  return r;
}

void RealtimeRunner::loop() noexcept {
  if (memory_locked_) prefault_stack();
  Clock& clock = *clock_;
  RealtimeResult& r = result_;
  const std::int64_t period = period_ns_;
  const double max_time_ns = options_.max_time * 1e9;
  std::int64_t max_cycle = 0, max_late = 0;  // ns
  const std::int64_t start = clock.now();
  std::int64_t k = 0;  // the next cycle's release: start + k period
  for (;;) {
    const std::int64_t release = start + k * period;
    if (cycle_.ended() || static_cast<double>(release - start) >= max_time_ns) break;
    if (options_.max_cycles > 0 && r.cycles >= options_.max_cycles) break;
    clock.sleep_until(release);
    if (halted_.load(std::memory_order_acquire)) break;  // the watchdog fired
    if ((options_.stop != nullptr && *options_.stop != 0) ||
        stop_requested_.load(std::memory_order_relaxed)) {
      r.stopped = true;
      break;
    }
    const std::int64_t woke = clock.now();
    max_late = std::max(max_late, woke - release);
    cycle_.step();
    if (options_.observer) options_.observer(cycle_);
    heartbeat_.store(++r.cycles, std::memory_order_release);
    const std::int64_t end = clock.now();
    max_cycle = std::max(max_cycle, end - woke);
    const std::int64_t next = release + period;
    if (end > next) ++r.overruns;
    if (end < next + period) {  // on time, or late by less than a period: the next at once
      ++k;
    } else {  // a whole period late or more: skip to the first release at or after the end
      const std::int64_t first = (end - start + period - 1) / period;
      r.missed_periods += first - (k + 1);
      k = first;
    }
  }
  r.max_cycle_time = static_cast<double>(max_cycle) * 1e-9;
  r.max_lateness = static_cast<double>(max_late) * 1e-9;
  {
    std::lock_guard<std::mutex> lock(watch_mutex_);  // after the loop: the run is over
    loop_done_ = true;
  }
  watch_wake_.notify_one();
}

void RealtimeRunner::watch() noexcept {
  using Steady = std::chrono::steady_clock;
  const auto timeout = std::chrono::duration_cast<Steady::duration>(
      std::chrono::duration<double>(options_.watchdog_timeout));
  const auto poll = std::max<Steady::duration>(timeout / 10, std::chrono::microseconds(100));
  std::unique_lock<std::mutex> lock(watch_mutex_);
  std::int64_t beat = heartbeat_.load(std::memory_order_acquire);
  auto beat_seen = Steady::now();  // when this watchdog saw `beat` first: the silence is longer
  while (!loop_done_) {
    watch_wake_.wait_for(lock, poll);
    if (loop_done_) break;
    const auto now = Steady::now();
    const std::int64_t b = heartbeat_.load(std::memory_order_acquire);
    if (b != beat) {
      beat = b;
      beat_seen = now;
    } else if (now - beat_seen >= timeout) {
      // End the run, then stop the robot a store later: with the flag set first, the stuck
      // cycle, once the halt frees it, is the last (halted first, a loaded machine could run
      // one more cycle before the flag was seen). The halt overrides whatever it writes.
      halted_.store(true, std::memory_order_release);
      robot_.halt();
      result_.watchdog_fired = true;
      result_.watchdog_cycle = b;
      break;
    }
  }
}

}  // namespace smp
