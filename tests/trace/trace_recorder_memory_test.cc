// A trace recorder without a file keeps in memory what one with a file writes: the same columns,
// text cells and numbers, bit for bit (`t` unrounded, the file's to 6 decimals).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "smp/control/lockstep.h"
#include "smp/trace/trace_recorder.h"
#include "support/scripted_run.h"

namespace smp {
namespace {

namespace fs = std::filesystem;

bool same_bits(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same(const Trace& memory, const Trace& file) {
  EXPECT_EQ(memory.header, file.header);
  ASSERT_EQ(memory.columns, file.columns);
  ASSERT_EQ(memory.rows(), file.rows());
  EXPECT_EQ(memory.states, file.states);
  for (std::size_t c = 0; c < file.columns.size(); ++c) {
    const std::string& name = file.columns[c];
    ASSERT_EQ(memory.values[c].size(), file.rows()) << name;
    EXPECT_EQ(memory.text[c], file.text[c]) << name;
    for (std::size_t r = 0; r < file.rows(); ++r) {
      const double m = memory.values[c][r], f = file.values[c][r];
      if (name == "t" && !std::isnan(f)) {
        EXPECT_EQ(fmt::format("{:.6f}", m), fmt::format("{:.6f}", f)) << "row " << r;
      } else {
        EXPECT_TRUE(same_bits(m, f)) << name << " row " << r << ": " << m << " vs " << f;
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
}

// Both recorders see every cycle of the scripted run, settling included; the memory one keeps
// only the skill's rows unless asked for all, as read_trace does.
TEST(TraceRecorderInMemory, KeepsWhatTheFileReadsBack) {
  for (const TraceRows rows : {TraceRows::kSkill, TraceRows::kAll}) {
    test::ScriptedRun run;
    auto& [definition, sensing, skill, robot, cycle] = run;
    const fs::path path =
        fs::temp_directory_path() / fmt::format("smp_trace_memory_{}.csv", ::getpid());
    double depth = 0;  // m
    TraceRecorder::Options options;
    options.capacity = 65536;  // the whole run: no drop
    options.header = {"smp-trace: 1", "seed: 7"};
    options.memory_rows = rows;
    TraceRecorder file(path.string(), skill, {{"truth.depth", &depth}}, options);
    TraceRecorder memory(skill, {{"truth.depth", &depth}}, options);
    run_lockstep(cycle, robot, 60.0, [&](const ControlCycle& c) {
      depth = -robot.cell.p.z();
      file.record(c);
      memory.record(c);
    });
    file.stop();
    memory.stop();
    EXPECT_EQ(memory.dropped(), 0u);
    EXPECT_EQ(memory.records(), file.records());
    EXPECT_EQ(memory.written(), memory.records());
    EXPECT_FALSE(memory.write_failed());
    const Trace kept = memory.take_trace();
    EXPECT_EQ(kept.path, "<memory>");
    EXPECT_GT(kept.rows(), 100u);
    expect_same(kept, read_trace(path.string(), rows));
    EXPECT_EQ(file.take_trace().rows(), 0u);  // a recorder with a file keeps nothing
    fs::remove(path);
  }
}

}  // namespace
}  // namespace smp
