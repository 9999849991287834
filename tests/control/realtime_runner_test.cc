// The real-time runner. Its overrun policy on a fake clock, exactly: releases at start + k
// period whatever the cycles take, an overrun counted, a long cycle's periods skipped to the
// next release instead of caught up. On the real clock, functionally only (the machine is
// shared: no timing is asserted beyond what absolute sleeps guarantee): a limit, a stop flag and
// a stop request end it at a cycle boundary, the watchdog halts a robot stuck in read() and
// stays quiet in a normal run, SCHED_FIFO and locked memory are reported either way, and the
// loop allocates nothing.
#include "smp/control/realtime_runner.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "support/alloc_counter.h"
#include "support/scripted_run.h"

namespace smp {
namespace {

constexpr std::int64_t kPeriod = 1'000'000;  // ns, the scripted skill's 1 ms

// Time moves only when told: a cycle "takes" what its observer adds; a sleep jumps to its
// deadline (never back). Records the deadlines slept to and the times cycles started.
class FakeClock final : public Clock {
 public:
  std::int64_t now() noexcept override { return t; }
  void sleep_until(std::int64_t until) noexcept override {
    if (sleeps < deadlines.size()) deadlines[sleeps] = until;
    ++sleeps;
    t = std::max(t, until);
    if (starts_recorded < starts.size()) starts[starts_recorded++] = t;
  }
  std::int64_t t = 5'000'000'000;  // an arbitrary origin
  std::array<std::int64_t, 64> deadlines{};
  std::array<std::int64_t, 64> starts{};  // when each sleep returned: the cycle's start
  std::size_t sleeps = 0, starts_recorded = 0;
};

// For the fake clock: normal scheduling, no memory locking, nothing but the pacing.
RealtimeOptions fake_options(FakeClock& clock, std::int64_t cycles) {
  RealtimeOptions o;
  o.priority = 0;
  o.lock_memory = false;
  o.max_cycles = cycles;
  o.clock = &clock;
  o.watchdog_timeout = 10.0;  // the watchdog watches real time; these runs take microseconds
  return o;
}

// Runs `cycles` cycles of the scripted skill, cycle k taking cost(k) ns of fake time (the
// scripted world advanced by a period after each, or its sensor would go stale).
template <class Cost>
RealtimeResult run_fake(FakeClock& clock, std::int64_t cycles, Cost cost) {
  test::ScriptedRun run;
  RealtimeOptions o = fake_options(clock, cycles);
  o.observer = [&](const ControlCycle& c) {
    clock.t += cost(c.cycles() - 1);
    run.robot.advance(1e-3);
  };
  RealtimeRunner runner(run.cycle, run.robot, o);
  return runner.run();
}

TEST(RealtimeRunnerPacing, ReleasesAreAbsoluteWhateverTheCyclesTake) {
  FakeClock clock;
  const std::int64_t start = clock.t;
  // Every cycle within its period, but each a different share of it.
  constexpr std::array<std::int64_t, 5> share = {10, 90, 30, 70, 50};  // % of the period
  const RealtimeResult r =
      run_fake(clock, 40, [&](std::int64_t k) { return share[k % 5] * kPeriod / 100; });
  EXPECT_EQ(r.cycles, 40);
  EXPECT_EQ(r.overruns, 0);
  EXPECT_EQ(r.missed_periods, 0);
  ASSERT_EQ(clock.sleeps, 40u);
  for (std::size_t k = 0; k < 40; ++k) {
    EXPECT_EQ(clock.deadlines[k], start + static_cast<std::int64_t>(k) * kPeriod) << k;
    EXPECT_EQ(clock.starts[k], clock.deadlines[k]) << k;  // no cycle started late
  }
  EXPECT_DOUBLE_EQ(r.max_cycle_time, 0.9e-3);
  EXPECT_DOUBLE_EQ(r.max_lateness, 0.0);
}

TEST(RealtimeRunnerPacing, ASlowCycleIsAnOverrunAndTheNextStartsAtOnceWithinItsPeriod) {
  FakeClock clock;
  const std::int64_t start = clock.t;
  // Cycle 3 takes 1.5 periods: it ends half-way through cycle 4's period.
  const RealtimeResult r =
      run_fake(clock, 10, [](std::int64_t k) { return k == 3 ? 3 * kPeriod / 2 : kPeriod / 10; });
  EXPECT_EQ(r.cycles, 10);
  EXPECT_EQ(r.overruns, 1);
  EXPECT_EQ(r.missed_periods, 0);
  EXPECT_EQ(clock.deadlines[4], start + 4 * kPeriod);  // its own release, already past
  EXPECT_EQ(clock.starts[4], start + 3 * kPeriod + 3 * kPeriod / 2);
  EXPECT_EQ(clock.deadlines[5], start + 5 * kPeriod);  // back on the grid
  EXPECT_EQ(clock.starts[5], start + 5 * kPeriod);
  EXPECT_DOUBLE_EQ(r.max_cycle_time, 1.5e-3);
  EXPECT_DOUBLE_EQ(r.max_lateness, 0.5e-3);
}

TEST(RealtimeRunnerPacing, ACycleOfThreeAndAHalfPeriodsSkipsToTheNextReleaseNotBackToBack) {
  FakeClock clock;
  const std::int64_t start = clock.t;
  // Cycle 2 takes 3.5 periods: it ends at release 5.5; releases 3, 4 and 5 have passed.
  const RealtimeResult r =
      run_fake(clock, 8, [](std::int64_t k) { return k == 2 ? 7 * kPeriod / 2 : kPeriod / 10; });
  EXPECT_EQ(r.cycles, 8);
  EXPECT_EQ(r.overruns, 1);
  EXPECT_EQ(r.missed_periods, 3);
  EXPECT_EQ(clock.deadlines[3], start + 6 * kPeriod);  // the next release after the end
  EXPECT_EQ(clock.starts[3], start + 6 * kPeriod);     // waited for it
  for (std::size_t k = 3; k < 8; ++k)
    EXPECT_EQ(clock.deadlines[k], start + static_cast<std::int64_t>(k + 3) * kPeriod) << k;
  EXPECT_DOUBLE_EQ(r.max_cycle_time, 3.5e-3);
  EXPECT_DOUBLE_EQ(r.max_lateness, 0.0);
}

TEST(RealtimeRunnerPacing, ACycleEndingExactlyTwoPeriodsLateMissesOneAndStartsTheNextAtOnce) {
  FakeClock clock;
  const std::int64_t start = clock.t;
  const RealtimeResult r =
      run_fake(clock, 4, [](std::int64_t k) { return k == 0 ? 2 * kPeriod : kPeriod / 10; });
  EXPECT_EQ(r.overruns, 1);
  EXPECT_EQ(r.missed_periods, 1);  // release 1
  EXPECT_EQ(clock.deadlines[1], start + 2 * kPeriod);
}

TEST(RealtimeRunnerPacing, MaxTimeEndsTheRunBeforeTheFirstReleaseAtOrAfterIt) {
  FakeClock clock;
  test::ScriptedRun run;
  RealtimeOptions o = fake_options(clock, 0);
  o.max_time = 0.0245;  // s: releases 0..24
  o.observer = [&](const ControlCycle&) {
    clock.t += kPeriod / 4;
    run.robot.advance(1e-3);
  };
  RealtimeRunner runner(run.cycle, run.robot, o);
  const RealtimeResult r = runner.run();
  EXPECT_EQ(r.cycles, 25);
  EXPECT_FALSE(r.finished || r.faulted || r.stopped || r.watchdog_fired);
}

TEST(RealtimeRunnerPacing, TheLoopAllocatesNothing) {
  FakeClock clock;
  test::ScriptedRun run;
  RealtimeOptions o = fake_options(clock, 3000);  // the tare, the skill's start, its first states
  std::size_t at_first = 0, at_last = 0;
  o.observer = [&](const ControlCycle& c) {
    clock.t += c.cycles() % 7 == 0 ? 3 * kPeriod : kPeriod / 2;  // overruns and skips too
    if (c.cycles() == 1) at_first = test::allocation_count();    // the cycle's thread
    at_last = test::allocation_count();
    run.robot.advance(1e-3);
  };
  RealtimeRunner runner(run.cycle, run.robot, o);
  const RealtimeResult r = runner.run();
  EXPECT_TRUE(r.cycles == 3000 || r.finished);
  EXPECT_GT(r.missed_periods, 0);
  EXPECT_TRUE(run.cycle.skill_started());
  EXPECT_EQ(at_last - at_first, 0u);
}

TEST(RealtimeRunner, RejectsBadOptions) {
  test::ScriptedRun run;
  const auto with = [](auto change) {
    RealtimeOptions o;
    o.priority = 0;
    o.lock_memory = false;
    change(o);
    return o;
  };
  EXPECT_THROW(RealtimeRunner(run.cycle, run.robot, with([](auto& o) { o.priority = 100; })),
               std::invalid_argument);
  EXPECT_THROW(RealtimeRunner(run.cycle, run.robot, with([](auto& o) { o.priority = -1; })),
               std::invalid_argument);
  EXPECT_THROW(
      RealtimeRunner(run.cycle, run.robot, with([](auto& o) { o.watchdog_timeout = 1e-3; })),
      std::invalid_argument);  // one period: not above it
  EXPECT_THROW(RealtimeRunner(run.cycle, run.robot, with([](auto& o) { o.max_time = 0.0; })),
               std::invalid_argument);
  EXPECT_THROW(RealtimeRunner(run.cycle, run.robot, with([](auto& o) { o.max_cycles = -1; })),
               std::invalid_argument);
}

TEST(RealtimeRunner, RunsOnce) {
  FakeClock clock;
  test::ScriptedRun run;
  RealtimeRunner runner(run.cycle, run.robot, fake_options(clock, 3));
  runner.run();
  EXPECT_THROW(runner.run(), std::logic_error);
}

// ---- the real clock ----

// Normal scheduling, memory not locked: the functional tests need neither.
RealtimeOptions plain_options(std::int64_t cycles) {
  RealtimeOptions o;
  o.priority = 0;
  o.lock_memory = false;
  o.max_cycles = cycles;
  o.watchdog_timeout = 2.0;  // s: generous, the machine is shared
  return o;
}

// The scripted world advanced by one period after each cycle, as the paced simulation does.
void advance_world(RealtimeOptions& o, test::ScriptedRun& run,
                   const std::function<void(const ControlCycle&)>& also = {}) {
  o.observer = [&run, also](const ControlCycle& c) {
    if (also) also(c);
    run.robot.advance(1e-3);
  };
}

TEST(RealtimeRunner, RunsTheCycleOnItsOwnThreadForTheCyclesAsked) {
  test::ScriptedRun run;
  RealtimeOptions o = plain_options(300);
  std::thread::id cycle_thread;
  advance_world(o, run, [&](const ControlCycle&) { cycle_thread = std::this_thread::get_id(); });
  RealtimeRunner runner(run.cycle, run.robot, o);
  const RealtimeResult r = runner.run();
  EXPECT_EQ(r.cycles, 300);
  EXPECT_EQ(run.cycle.cycles(), 300);
  EXPECT_NE(cycle_thread, std::this_thread::get_id());
  EXPECT_FALSE(r.finished || r.faulted || r.stopped || r.watchdog_fired);
  EXPECT_FALSE(run.robot.halted());
  EXPECT_EQ(r.watchdog_cycle, -1);
  // Absolute releases: 300 cycles cannot take less than 299 periods (only more, on a busy
  // machine: nothing is asserted about that).
  EXPECT_GE(r.wall_time, 0.299);
  EXPECT_GT(r.max_cycle_time, 0.0);
  EXPECT_TRUE(run.cycle.skill_started());  // the tare's 0.2 s went by
}

TEST(RealtimeRunner, TheStopFlagEndsItAtTheCycleBoundary) {
  test::ScriptedRun run;
  volatile std::sig_atomic_t stop = 0;
  RealtimeOptions o = plain_options(0);
  o.stop = &stop;
  advance_world(o, run, [&](const ControlCycle& c) {
    if (c.cycles() == 100) stop = SIGTERM;
  });
  RealtimeRunner runner(run.cycle, run.robot, o);
  const RealtimeResult r = runner.run();
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.cycles, 100);  // the cycle that set it is the last one
  EXPECT_FALSE(r.watchdog_fired);
}

TEST(RealtimeRunner, RequestStopFromAnotherThreadEndsIt) {
  test::ScriptedRun run;
  RealtimeOptions o = plain_options(0);
  std::atomic<std::int64_t> cycles{0};
  advance_world(o, run, [&](const ControlCycle& c) { cycles.store(c.cycles()); });
  RealtimeRunner runner(run.cycle, run.robot, o);
  std::thread stopper([&] {
    while (cycles.load() < 50) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    runner.request_stop();
  });
  const RealtimeResult r = runner.run();
  stopper.join();
  EXPECT_TRUE(r.stopped);
  EXPECT_GE(r.cycles, 50);
  EXPECT_LT(r.cycles, 60'000);  // well before max_time
}

// A robot stuck in its I/O: from the `block_at`-th read on, read() blocks until halt() (which
// aborts it, as a driver's halt would abort a pending transfer).
class BlockingRobot final : public RobotIo, public Haltable {
 public:
  explicit BlockingRobot(int block_at) : block_at_(block_at) {}
  void read(RobotState& s) noexcept override {
    if (++reads_ >= block_at_) {
      std::unique_lock<std::mutex> lock(m_);
      halted_cv_.wait(lock, [&] { return halted_; });
    }
    inner_.advance(1e-3);  // the world's time goes on: the sensor's samples stay fresh
    inner_.read(s);
  }
  void write(const Twist& v) noexcept override {
    std::lock_guard<std::mutex> lock(m_);
    if (halted_) ++writes_after_halt_;
    inner_.write(v);
  }
  void halt() noexcept override {
    {
      std::lock_guard<std::mutex> lock(m_);
      halted_ = true;
      halt_thread_ = std::this_thread::get_id();
    }
    halted_cv_.notify_all();
    inner_.halt();
  }
  bool halted() {
    std::lock_guard<std::mutex> lock(m_);
    return halted_;
  }
  std::thread::id halt_thread() {
    std::lock_guard<std::mutex> lock(m_);
    return halt_thread_;
  }
  test::ScriptedRobot& inner() { return inner_; }

 private:
  int block_at_;
  int reads_ = 0;  // the cycle's thread (and the constructor's read)
  std::mutex m_;
  std::condition_variable halted_cv_;
  bool halted_ = false;
  int writes_after_halt_ = 0;
  std::thread::id halt_thread_;
  test::ScriptedRobot inner_;
};

struct BlockingRun {
  explicit BlockingRun(int block_at)
      : definition(test::load_scripted_skill()),
        sensing(definition.sensing),
        skill(definition),
        robot(block_at),
        cycle(robot, sensing, skill) {}
  skill::SkillDefinition definition;
  skill::SensingChain sensing;
  skill::SkillMachine skill;
  BlockingRobot robot;
  ControlCycle cycle;
};

TEST(RealtimeRunnerWatchdog, HaltsTheRobotWhenTheCycleBlocksAndEndsTheRun) {
  BlockingRun run(22);  // the constructor's read, then cycles 0..19; cycle 20 blocks
  RealtimeOptions o = plain_options(0);
  o.watchdog_timeout = 0.1;  // s
  RealtimeRunner runner(run.cycle, run.robot, o);
  const RealtimeResult r = runner.run();
  EXPECT_TRUE(r.watchdog_fired);
  EXPECT_EQ(r.watchdog_cycle, 20);
  EXPECT_TRUE(run.robot.halted());
  EXPECT_TRUE(run.robot.inner().halted());
  EXPECT_NE(run.robot.halt_thread(), std::this_thread::get_id());  // the watchdog's thread
  EXPECT_EQ(r.cycles, 21);  // the stuck cycle finished once halted, and was the last
  EXPECT_FALSE(r.stopped || r.finished);
  EXPECT_GE(r.wall_time, 0.1);  // not before the timeout
}

TEST(RealtimeRunnerWatchdog, StaysQuietInANormalRun) {
  test::ScriptedRun run;
  RealtimeOptions o = plain_options(400);
  o.watchdog_timeout = 1.0;  // s
  advance_world(o, run);
  RealtimeRunner runner(run.cycle, run.robot, o);
  const RealtimeResult r = runner.run();
  EXPECT_EQ(r.cycles, 400);
  EXPECT_FALSE(r.watchdog_fired);
  EXPECT_EQ(r.watchdog_cycle, -1);
  EXPECT_FALSE(run.robot.halted());
}

// SCHED_FIFO and locked memory, as asked by default: granted or refused depends on the machine
// (a container usually refuses); either way the run goes on and the report is consistent.
TEST(RealtimeRunner, ReportsSchedulingAndMemoryLockingAsGrantedOrWarned) {
  test::ScriptedRun run;
  RealtimeOptions o;  // priority 80, memory locked
  o.max_cycles = 100;
  o.watchdog_timeout = 2.0;
  advance_world(o, run);
  RealtimeRunner runner(run.cycle, run.robot, o);
  const auto names = [](const std::vector<std::string>& w, const char* what) {
    for (const std::string& line : w) {
      if (line.find(what) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_NE(runner.realtime_scheduling(), names(runner.warnings(), "SCHED_FIFO"));
  EXPECT_NE(runner.memory_locked(), names(runner.warnings(), "memory"));
  const RealtimeResult r = runner.run();
  EXPECT_EQ(r.cycles, 100);
  EXPECT_EQ(r.realtime_scheduling, runner.realtime_scheduling());
  EXPECT_EQ(r.memory_locked, runner.memory_locked());
  EXPECT_EQ(r.warnings, runner.warnings());
  EXPECT_NE(r.realtime_scheduling, names(r.warnings, "SCHED_FIFO"));
  if (!r.realtime_scheduling) {
    EXPECT_TRUE(names(r.warnings, "SCHED_FIFO priority 80 refused"));
  }
}

TEST(RealtimeRunner, NormalSchedulingAskedForIsNoWarning) {
  test::ScriptedRun run;
  RealtimeRunner runner(run.cycle, run.robot, plain_options(1));
  EXPECT_FALSE(runner.realtime_scheduling());
  EXPECT_FALSE(runner.memory_locked());
  EXPECT_TRUE(runner.warnings().empty());
}

TEST(RealtimeRunner, TheLoopAllocatesNothingOnTheRealClock) {
  test::ScriptedRun run;
  RealtimeOptions o = plain_options(400);
  std::size_t at_first = 0, at_last = 0;
  advance_world(o, run, [&](const ControlCycle& c) {
    if (c.cycles() == 1) at_first = test::allocation_count();  // the cycle's thread's count
    at_last = test::allocation_count();
  });
  RealtimeRunner runner(run.cycle, run.robot, o);
  const RealtimeResult r = runner.run();
  EXPECT_EQ(r.cycles, 400);
  EXPECT_EQ(at_last - at_first, 0u);
}

}  // namespace
}  // namespace smp
