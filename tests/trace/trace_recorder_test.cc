#include "smp/trace/trace_recorder.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "smp/control/lockstep.h"
#include "smp/report/figures.h"
#include "smp/trace/trace_writer.h"
#include "support/alloc_counter.h"
#include "support/scripted_run.h"

namespace smp {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / fmt::format("smp_trace_recorder_{}_{}", ::getpid(), name);
}

std::vector<std::string> lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The same scripted run written by the synchronous TraceWriter and through the ring: after the
// recorder's comment lines, every line is the writer's with `seq,` in front, seq counting 0, 1,
// 2, ... and read_trace reads both to the same values column by column.
TEST(TraceRecorder, WritesTheSynchronousWritersRowsWithASeqColumnAndLosesNone) {
  test::ScriptedRun run;
  auto& [definition, sensing, skill, robot, cycle] = run;
  const fs::path old_path = temp("writer.csv"), new_path = temp("recorder.csv");
  double depth = 0;  // m
  std::uint64_t records = 0, dropped = 0;
  {
    TraceWriter writer(old_path.string(), skill, {{"truth.depth", &depth}});
    TraceRecorder::Options options;
    options.capacity =
        65536;  // the whole run (60 s at most at 1 kHz): no drop however slow the writer
    options.header = {"smp-trace: 1", "seed: 7"};
    TraceRecorder recorder(new_path.string(), skill, {{"truth.depth", &depth}}, options);
    run_lockstep(cycle, robot, 60.0, [&](const ControlCycle& c) {
      depth = -robot.cell.p.z();
      writer.write(c);
      recorder.record(c);
    });
    recorder.stop();
    records = recorder.records();
    dropped = recorder.dropped();
    EXPECT_EQ(recorder.written(), records);
    EXPECT_FALSE(recorder.write_failed());
  }
  const auto old_lines = lines(old_path), new_lines = lines(new_path);
  ASSERT_EQ(new_lines.size(), old_lines.size() + 2);
  EXPECT_EQ(new_lines[0], "# smp-trace: 1");
  EXPECT_EQ(new_lines[1], "# seed: 7");
  EXPECT_EQ(new_lines[2], "seq," + old_lines[0]);
  for (std::size_t i = 1; i < old_lines.size(); ++i)
    ASSERT_EQ(new_lines[i + 2], fmt::format("{},{}", i - 1, old_lines[i])) << "row " << i;
  EXPECT_EQ(records, old_lines.size() - 1);
  EXPECT_GT(records, 1000u);
  EXPECT_EQ(dropped, 0u);

  const Trace a = read_trace(old_path.string()), b = read_trace(new_path.string());
  EXPECT_EQ(b.header, (std::vector<std::string>{"smp-trace: 1", "seed: 7"}));
  ASSERT_EQ(b.columns.size(), a.columns.size() + 1);
  EXPECT_EQ(b.columns[0], "seq");
  EXPECT_EQ(b.states, a.states);
  for (std::size_t c = 0; c < a.columns.size(); ++c) {
    if (a.columns[c] == "state") continue;
    const auto& x = a.values[c];
    const auto& y = b.column(a.columns[c]);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t r = 0; r < x.size(); ++r) {
      if (std::isnan(x[r]))
        ASSERT_TRUE(std::isnan(y[r])) << a.columns[c] << " row " << r;
      else
        ASSERT_EQ(x[r], y[r]) << a.columns[c] << " row " << r;
    }
  }
  for (std::size_t r = 0; r < b.rows(); ++r) ASSERT_EQ(b.column("seq")[r], static_cast<double>(r));
  fs::remove(old_path);
  fs::remove(new_path);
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
    EXPECT_NE(std::string(e.what()).find("room for 32"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

}  // namespace
}  // namespace smp
