#include "smp/trace/trace_recorder.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "smp/control/lockstep.h"
#include "smp/report/figures.h"
#include "support/alloc_counter.h"
#include "support/scripted_run.h"

namespace smp {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / fmt::format("smp_trace_recorder_{}_{}", ::getpid(), name);
}

// What one cycle showed the observer, kept to compare with what the trace reads back.
struct Seen {
  CyclePhase phase;
  std::string state;
  double t;
  RobotState read;
  Twist cmd, ref, out;
  Wrench wrench;
  std::string events;
};

void expect_bits(double recorded, double seen, const std::string& what) {
  if (std::isnan(seen))
    EXPECT_TRUE(std::isnan(recorded)) << what;
  else
    EXPECT_EQ(std::memcmp(&recorded, &seen, sizeof seen), 0) << what << ": " << recorded << " vs " << seen;
}

// Every cycle of a scripted run, settling included, is one row, seq counting 0, 1, 2, ..., and
// every number reads back to the same bits: the phase, the state, the events that were raised,
// the skill's commands, what was written, the conditioned wrench and what the robot returned.
TEST(TraceRecorder, EveryCycleIsARowThatReadsBackBitForBit) {
  test::ScriptedRun run;
  auto& [definition, sensing, skill, robot, cycle] = run;
  const fs::path path = temp("recorder.csv");
  double depth = 0;  // m
  std::vector<Seen> seen;
  std::uint64_t records = 0;
  {
    TraceRecorder::Options options;
    options.capacity = 65536;  // the whole run (60 s at most at 1 kHz): no drop however slow the writer
    options.header = {"smp-trace: 1", "seed: 7"};
    TraceRecorder recorder(path.string(), skill, {{"truth.depth", &depth}}, options);
    std::size_t transitions = 0;
    run_lockstep(cycle, robot, 60.0, [&](const ControlCycle& c) {
      depth = -robot.cell.p.z();
      recorder.record(c);
      const bool settling = c.phase() == CyclePhase::kSettling;
      std::string events;
      for (; transitions < c.skill().transitions().size(); ++transitions) {
        const skill::TransitionRecord& t = c.skill().transitions()[transitions];
        events = definition.instances[t.instance].name + "." + std::string(event_name(t.event));
      }
      seen.push_back({c.phase(), settling ? "" : definition.states[c.skill().state()].name,
                      settling ? std::nan("") : c.skill().bus().t, c.robot_state(),
                      c.skill().commanded(), c.skill().reference(), c.written(),
                      c.skill().bus().wrench, events});
    });
    recorder.stop();
    records = recorder.records();
    EXPECT_EQ(recorder.written(), records);
    EXPECT_EQ(recorder.dropped(), 0u);
    EXPECT_FALSE(recorder.write_failed());
  }
  const Trace t = read_trace(path.string(), TraceRows::kAll);
  EXPECT_EQ(t.header, (std::vector<std::string>{"smp-trace: 1", "seed: 7"}));
  const std::vector<std::string> first{"seq", "t", "state", "phase", "events", "supervisor",
                                       "cmd_vx", "cmd_vy", "cmd_vz", "cmd_wx", "cmd_wy", "cmd_wz",
                                       "ref_vx"};
  ASSERT_GT(t.columns.size(), first.size());
  EXPECT_EQ(std::vector<std::string>(t.columns.begin(), t.columns.begin() + 13), first);
  EXPECT_EQ(t.columns.back(), "robot.fault");
  ASSERT_EQ(t.rows(), seen.size());
  EXPECT_EQ(records, seen.size());
  std::size_t settling = 0, with_events = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const Seen& s = seen[r];
    const std::string at = fmt::format("row {}", r);
    ASSERT_EQ(t.column("seq")[r], static_cast<double>(r));
    EXPECT_EQ(t.text_column("phase")[r], phase_name(s.phase)) << at;
    EXPECT_EQ(t.states[r], s.state) << at;
    EXPECT_EQ(t.text_column("supervisor")[r], "ok") << at;
    if (s.phase == CyclePhase::kSettling) {
      ++settling;
      EXPECT_TRUE(std::isnan(t.column("t")[r])) << at;
    } else {
      EXPECT_NEAR(t.column("t")[r], s.t, 1e-9) << at;
    }
    // The event that fired a transition is in its row's events.
    if (!s.events.empty()) {
      ++with_events;
      EXPECT_NE(t.text_column("events")[r].find(s.events), std::string::npos)
          << at << ": '" << t.text_column("events")[r] << "' lacks " << s.events;
    }
    const char* axes[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    const char* wrench[] = {"fx", "fy", "fz", "tx", "ty", "tz"};
    for (int i = 0; i < 6; ++i) {
      expect_bits(t.column(fmt::format("cmd_{}", axes[i]))[r], s.cmd.vector[i], at);
      expect_bits(t.column(fmt::format("ref_{}", axes[i]))[r], s.ref.vector[i], at);
      expect_bits(t.column(fmt::format("out_{}", axes[i]))[r], s.out.vector[i], at);
      expect_bits(t.column(wrench[i])[r], s.wrench.vector[i], at);
      expect_bits(t.column(fmt::format("robot.{}", axes[i]))[r], s.read.twist.vector[i], at);
      expect_bits(t.column(fmt::format("robot.{}", wrench[i]))[r], s.read.wrench.wrench.vector[i], at);
    }
    expect_bits(t.column("x")[r], s.read.task_T_tool.position.x(), at);
    expect_bits(t.column("robot.qw")[r], s.read.task_T_tool.orientation.w(), at);
    expect_bits(t.column("robot.qz")[r], s.read.task_T_tool.orientation.z(), at);
    expect_bits(t.column("robot.t")[r], s.read.t, at);
    expect_bits(t.column("robot.stamp")[r], s.read.wrench.stamp, at);
    EXPECT_EQ(t.column("robot.seq")[r], static_cast<double>(s.read.wrench.seq)) << at;
    EXPECT_EQ(t.column("robot.fault")[r], static_cast<double>(s.read.fault)) << at;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(settling, 10u);   // the tare's window
  EXPECT_GE(with_events, 3u);  // find_edge -> lift_clear -> insert -> mated
  EXPECT_EQ(read_trace(path.string()).rows(), seen.size() - settling);  // the skill's rows
  fs::remove(path);
}

// The cycle side of the trace touches no heap: a thousand records of a running skill.
TEST(TraceRecorder, RecordMakesNoHeapAllocation) {
  test::ScriptedRun run;
  auto& [definition, sensing, skill, robot, cycle] = run;
  const fs::path path = temp("alloc.csv");
  TraceRecorder recorder(path.string(), skill);
  while (!cycle.skill_started()) {
    cycle.step();
    robot.advance(1e-3);
  }
  std::size_t allocations = 0;
  for (int k = 0; k < 1000; ++k) {
    cycle.step();
    const test::AllocationScope scope;
    recorder.record(cycle);
    allocations += scope.allocations();
    robot.advance(1e-3);
  }
  EXPECT_EQ(allocations, 0u);
  recorder.stop();
  EXPECT_EQ(recorder.records(), 1000u);
  EXPECT_EQ(recorder.written() + recorder.dropped(), 1000u);
  fs::remove(path);
}

// A ring of 4 records and 20,000 records pushed as fast as the cycle goes: the writer cannot
// keep up, and every record is either in the trace or counted; the gaps in seq are the drops.
TEST(TraceRecorder, ALossToAFullRingIsCountedAndShowsAsGapsInSeq) {
  test::ScriptedRun run;
  auto& [definition, sensing, skill, robot, cycle] = run;
  while (!cycle.skill_started()) {
    cycle.step();
    robot.advance(1e-3);
  }
  const fs::path path = temp("drops.csv");
  TraceRecorder::Options options;
  options.capacity = 4;
  TraceRecorder recorder(path.string(), skill, {}, options);
  for (int k = 0; k < 20000; ++k) recorder.record(cycle);
  recorder.stop();
  EXPECT_EQ(recorder.records(), 20000u);
  EXPECT_EQ(recorder.written() + recorder.dropped(), 20000u);
  EXPECT_GT(recorder.dropped(), 0u);
  recorder.record(cycle);  // after stop(): nothing more
  EXPECT_EQ(recorder.records(), 20000u);

  const Trace t = read_trace(path.string());
  ASSERT_EQ(t.rows(), recorder.written());
  const auto& seq = t.column("seq");
  double gaps = seq.empty() ? 20000 : seq.front() + (19999 - seq.back());
  for (std::size_t r = 1; r < seq.size(); ++r) {
    ASSERT_GT(seq[r], seq[r - 1]);
    gaps += seq[r] - seq[r - 1] - 1;
  }
  EXPECT_EQ(gaps, static_cast<double>(recorder.dropped()));
  fs::remove(path);
}

// Rows reach the file while the run goes on (within flush_period), not only at stop(): a run
// killed outright leaves them.
TEST(TraceRecorder, FlushesWholeRowsWhileRunning) {
  test::ScriptedRun run;
  auto& [definition, sensing, skill, robot, cycle] = run;
  while (!cycle.skill_started()) {
    cycle.step();
    robot.advance(1e-3);
  }
  const fs::path path = temp("flush.csv");
  TraceRecorder recorder(path.string(), skill);  // flush_period 100 ms
  for (int k = 0; k < 10; ++k) recorder.record(cycle);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const Trace t = read_trace(path.string());  // the recorder still running
  EXPECT_EQ(t.rows(), 10u);
  EXPECT_EQ(recorder.written(), 10u);
  recorder.stop();
  fs::remove(path);
}

// A full disk part way through: the file keeps only whole rows, written() counts them, and the
// error is kept. A file-size limit stands in for the full disk (EFBIG where a disk gives ENOSPC).
TEST(TraceRecorder, KeepsOnlyWholeRowsWhenTheDiskFills) {
  test::ScriptedRun run;
  auto& [definition, sensing, skill, robot, cycle] = run;
  const fs::path path = temp("full.csv");
  TraceRecorder::Options options;
  options.capacity = 4096;
  options.flush_records = 7;  // small writes, so that one fails part way through a row
  TraceRecorder recorder(path.string(), skill, {}, options);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit old_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  rlimit small = old_limit;
  small.rlim_cur = fs::file_size(path) + 20000;  // the header and some 20 kB of rows
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  for (int k = 0; k < 1000; ++k) {
    cycle.step();
    recorder.record(cycle);
    robot.advance(1e-3);
  }
  recorder.stop();
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(recorder.write_failed());
  EXPECT_EQ(recorder.write_error(), EFBIG);
  EXPECT_GT(recorder.written(), 0u);
  EXPECT_LT(recorder.written(), 1000u);
  EXPECT_LE(fs::file_size(path), small.rlim_cur);
  const Trace t = read_trace(path.string(), TraceRows::kAll);  // whole rows only: reads back
  EXPECT_EQ(t.rows(), recorder.written());
  const std::vector<double>& seq = t.column("seq");
  for (std::size_t i = 0; i < seq.size(); ++i) ASSERT_EQ(seq[i], static_cast<double>(i));
  fs::remove(path);
}

TEST(TraceRecorder, RefusesMoreColumnsThanARecordHoldsAtSetup) {
  test::ScriptedRun run;
  const double x = 0;
  std::vector<std::pair<std::string, const double*>> extra;
  for (std::size_t i = 0; i < TraceRecord::kMaxColumns; ++i)
    extra.emplace_back(fmt::format("extra{}", i), &x);
  const fs::path path = temp("columns.csv");
  try {
    TraceRecorder recorder(path.string(), run.skill, extra);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fmt::format("room for {}", TraceRecord::kMaxColumns)), std::string::npos)
        << e.what();
  }
  fs::remove(path);
}

}  // namespace
}  // namespace smp
