#pragma once
// The real-time runner: the control cycle on a thread of its own, once per control period of
// the skill (`cycle.skill().definition().control_period`), for a robot that keeps its own time
// (hardware, or the simulated cell paced in wall-clock time). docs/realtime.md describes it.
//
// - Pacing: cycle k is released at start + k period (absolute sleeps on the clock, integer ns):
//   a cycle that takes longer or wakes late does not shift the ones after it.
// - Scheduling: the cycle's thread asks for SCHED_FIFO at `priority`, the process for
//   mlockall(MCL_CURRENT | MCL_FUTURE). Either may be refused (EPERM in a container, a memlock
//   limit): the run goes on without it, and the setup says so in warnings(), built once in the
//   constructor for the caller to print.
// - Overruns: a cycle (step and observer) that ends after the next release is an overrun. If it
//   ended less than one whole period late, the next cycle starts at once (late, within its own
//   period). If it ended a whole period late or more, the periods that went by are skipped, not
//   caught up: the next cycle waits for the first release at or after the end, and the skipped
//   releases count as missed periods. Cycles never run back to back to make up for lost time.
// - Watchdog: a second thread (SCHED_FIFO one above the cycle's when granted) watches a heartbeat
//   the cycle bumps after every cycle. Silent for `watchdog_timeout`, it halts the robot
//   (Haltable::halt, from the watchdog's thread) and ends the run: the cycle's thread, if its
//   stuck call ever returns, finishes that cycle and stops. The watchdog watches in real time
//   (the monotonic clock), whatever clock paces the cycles.
// - The loop (cycle thread) makes no allocation, lock, I/O or exception: its counters are plain
//   integers, the heartbeat and the stop requests atomics.
#include <atomic>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "smp/control/clock.h"
#include "smp/control/cycle.h"
#include "smp/robot/robot_io.h"

namespace smp {

struct RealtimeOptions {
  // SCHED_FIFO priority of the cycle's thread, 1-99 (the watchdog's is one above, at most 99);
  // 0: normal scheduling, not asked for.
  int priority = 80;
  bool lock_memory = true;  // mlockall(MCL_CURRENT | MCL_FUTURE) for the runner's lifetime
  // s, how long the heartbeat may stay still before the watchdog halts the robot; more than one
  // control period. 50 ms: at 1 kHz, 50 periods, well above the scheduling latency of a healthy
  // loop on a stock kernel under load (a few ms; late cycles are counted, not halted), while a
  // tool at the skills' 5 mm/s travels 0.25 mm on its last command before the halt.
  double watchdog_timeout = 0.05;
  double max_time = 60.0;       // s from the first release: no cycle is released at or after it
  std::int64_t max_cycles = 0;  // cycles at most (0: no limit)
  // Called on the cycle's thread after every cycle, inside its period (its time counts in the
  // cycle's): it must be real-time safe (no allocation, lock, I/O or exception). May be empty.
  std::function<void(const ControlCycle&)> observer;
  // Nonzero (e.g. set by a signal handler): the run ends at the next cycle boundary. May be
  // null. The runner's threads block the asynchronous signals, so handlers run on the caller's.
  const volatile std::sig_atomic_t* stop = nullptr;
  Clock* clock = nullptr;  // paces the cycles; null: a MonotonicClock. Outlives the runner.
};

struct RealtimeResult {
  std::int64_t cycles = 0;           // cycles run
  std::int64_t overruns = 0;         // cycles that ended after the next cycle's release
  std::int64_t missed_periods = 0;   // releases skipped without a cycle
  double max_cycle_time = 0.0;       // s, the longest cycle, wake-up to the end of the observer
  double max_lateness = 0.0;         // s, the latest start of a cycle after its release
  double wall_time = 0.0;            // s, the whole run on the monotonic clock
  bool finished = false;             // the skill reached a final state
  bool faulted = false;              // the supervisor stopped it
  bool stopped = false;              // *stop or request_stop() asked it to
  bool watchdog_fired = false;       // the watchdog halted the robot (and ended the run)
  std::int64_t watchdog_cycle = -1;  // the cycles completed when it fired (-1: it did not)
  // None of finished, faulted, stopped, watchdog_fired: the time or cycle limit ran out.
  bool realtime_scheduling = false;   // the cycle's thread ran at SCHED_FIFO
  bool memory_locked = false;         // mlockall succeeded
  std::vector<std::string> warnings;  // what the setup could not have, one line each
};

class RealtimeRunner {
 public:
  using Options = RealtimeOptions;

  // Setup: locks memory and checks that SCHED_FIFO is granted (a short-lived thread asks for
  // it), building the warnings. cycle and robot (the cycle's robot, halted by the watchdog)
  // outlive the runner. @throw std::invalid_argument for a priority outside 0-99, a watchdog
  // timeout not above one period, a max_time not above 0 or a negative max_cycles.
  RealtimeRunner(ControlCycle& cycle, Haltable& robot, Options options = Options());
  ~RealtimeRunner();  // unlocks the memory it locked
  RealtimeRunner(const RealtimeRunner&) = delete;
  RealtimeRunner& operator=(const RealtimeRunner&) = delete;

  // What the setup got; the same in the result.
  bool realtime_scheduling() const noexcept { return realtime_scheduling_; }
  bool memory_locked() const noexcept { return memory_locked_; }
  const std::vector<std::string>& warnings() const noexcept { return warnings_; }
  double period() const noexcept { return static_cast<double>(period_ns_) * 1e-9; }  // s

  // Starts the watchdog and the cycle's thread, blocks until the run ends (the skill finishes,
  // the supervisor faults, a limit runs out, a stop, the watchdog) and joins both. Once per
  // runner: @throw std::logic_error on a second call, std::system_error if no thread starts.
  RealtimeResult run();

  // Any thread, during run(): ends the run at the next cycle boundary (result.stopped).
  void request_stop() noexcept { stop_requested_.store(true, std::memory_order_relaxed); }

 private:
  void loop() noexcept;   // the cycle's thread
  void watch() noexcept;  // the watchdog's thread

  ControlCycle& cycle_;
  Haltable& robot_;
  Options options_;
  MonotonicClock monotonic_;
  Clock* clock_;
  std::int64_t period_ns_;
  bool realtime_scheduling_ = false;
  bool memory_locked_ = false;
  bool ran_ = false;
  std::vector<std::string> warnings_;
  RealtimeResult result_;  // the cycle's thread writes its counters; read after the join

  std::atomic<std::int64_t> heartbeat_{0};  // cycles completed
  std::atomic<bool> halted_{false};         // the watchdog fired
  std::atomic<bool> stop_requested_{false};
  std::mutex watch_mutex_;  // the watchdog's wait; the cycle's thread takes it once, at its end
  std::condition_variable watch_wake_;
  bool loop_done_ = false;  // under watch_mutex_
};

}  // namespace smp
