#include "smp/trace/replay.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "smp/control/lockstep.h"
#include "smp/trace/trace_recorder.h"
#include "support/scripted_run.h"

namespace smp {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / fmt::format("smp_replay_{}_{}", ::getpid(), name);
}

// The scripted D-connector run, traced as `smp run` traces it (a truth column included).
struct RecordedRun {
  fs::path path = temp("recorded.csv"), replay = temp("replay.csv");
  Trace trace;
  RecordedRun() {
    test::ScriptedRun run;
    double depth = 0;  // m
    TraceRecorder::Options options;
    options.capacity = 65536;
    TraceRecorder recorder(path.string(), run.skill, {{"truth.depth", &depth}}, options);
    run_lockstep(run.cycle, run.robot, 60.0, [&](const ControlCycle& c) {
      depth = -run.robot.cell.p.z();
      recorder.record(c);
    });
    recorder.stop();
    trace = read_trace(path.string(), TraceRows::kAll);
  }
  ~RecordedRun() {
    fs::remove(path);
    fs::remove(replay);
  }
  std::size_t row_of(const std::string& state) const {
    for (const TraceTransition& t : trace_transitions(trace)) {
      if (t.to == state) return t.row;
    }
    return SIZE_MAX;
  }
};

TEST(Replay, TheSameSkillOnItsRecordedSensingIsBitIdentical) {
  const RecordedRun run;
  const ReplayReport r =
      replay_trace(run.trace, test::load_scripted_skill(), SupervisorLimits(), run.replay.string());
  EXPECT_TRUE(r.identical());
  EXPECT_FALSE(r.first) << r.first->column << " row " << r.first->row;
  EXPECT_EQ(r.replayed_rows, r.recorded_rows);
  EXPECT_GT(r.recorded_rows, 1000u);
  EXPECT_EQ(r.not_compared, std::vector<std::string>{"truth.depth"});
  EXPECT_TRUE(r.replay_only.empty());
  EXPECT_EQ(r.compared.size(), run.trace.columns.size() - 1);
  ASSERT_EQ(r.replayed_transitions.size(), r.recorded_transitions.size());
  ASSERT_GE(r.recorded_transitions.size(), 4u);  // start, lift_clear, insert, mated
  EXPECT_EQ(r.recorded_transitions.back().to, "mated");
  EXPECT_EQ(r.replayed_transitions.back().to, "mated");
  EXPECT_EQ(r.replayed_final_phase, "finished");
}

// Goal detection turned off offline: the replay departs in the very cycle the recorded run
// declared the goal, and runs on over the rest of the recording.
TEST(Replay, ARetunedSkillDepartsWhereItsDecisionChanges) {
  const RecordedRun run;
  const std::size_t goal = run.row_of("mated");
  ASSERT_NE(goal, SIZE_MAX);
  const ReplayReport r =
      replay_trace(run.trace, test::load_scripted_skill({{"goal_detection", "false"}}),
                   SupervisorLimits(), run.replay.string());
  EXPECT_FALSE(r.identical());
  ASSERT_TRUE(r.first);
  EXPECT_EQ(r.first->row, goal);
  EXPECT_EQ(r.first->column, "state");
  EXPECT_EQ(r.first->recorded, "mated");
  EXPECT_NE(r.first->replayed, "mated");
  EXPECT_EQ(r.replayed_rows, r.recorded_rows);  // it never finishes: the recording runs out
  EXPECT_EQ(r.replayed_transitions.size() + 1, r.recorded_transitions.size());
}

// One sensor reading changed in the recording: the replay differs in that cycle, not before.
TEST(Replay, AChangedSensorReadingShowsInItsOwnCycle) {
  RecordedRun run;
  const std::size_t k = run.row_of("insert") + 100;
  ASSERT_LT(k, run.trace.rows());
  run.trace.values[static_cast<std::size_t>(run.trace.index("robot.fz"))][k] += 0.5;  // N
  const ReplayReport r =
      replay_trace(run.trace, test::load_scripted_skill(), SupervisorLimits(), run.replay.string());
  ASSERT_TRUE(r.first);
  EXPECT_EQ(r.first->row, k);
  ASSERT_TRUE(r.first_command);
  EXPECT_EQ(r.first_command->row, k);  // the accommodation answers the force in the same cycle
}

// Streamed from the file (what `smp replay` does, for a trace of any length): the same report
// as from the trace in memory, bit-identical, and a retuned skill departs at the same cell.
TEST(Replay, StreamedFromTheFileAsFromMemory) {
  const RecordedRun run;
  const ReplayReport streamed = replay_trace_file(run.path.string(), test::load_scripted_skill(),
                                                  SupervisorLimits(), run.replay.string());
  EXPECT_TRUE(streamed.identical());
  EXPECT_EQ(streamed.recorded_rows, run.trace.rows());
  EXPECT_EQ(streamed.recorded_transitions.size(), trace_transitions(run.trace).size());
  const auto retuned = [] { return test::load_scripted_skill({{"goal_detection", "false"}}); };
  const ReplayReport a =
      replay_trace_file(run.path.string(), retuned(), SupervisorLimits(), run.replay.string());
  const ReplayReport b =
      replay_trace(run.trace, retuned(), SupervisorLimits(), run.replay.string());
  ASSERT_TRUE(a.first && b.first);
  EXPECT_EQ(a.first->row, b.first->row);
  EXPECT_EQ(a.first->column, b.first->column);
  EXPECT_EQ(a.differing_cells, b.differing_cells);
  EXPECT_EQ(a.replayed_rows, b.replayed_rows);
  EXPECT_EQ(a.replayed_final_phase, b.replayed_final_phase);
}

// A tighter supervisor limit replayed: the force stop comes where the recorded force passes it.
TEST(Replay, ATighterForceLimitStopsWhereTheRecordedForcePassesIt) {
  const RecordedRun run;
  const std::vector<double>& fx = run.trace.column("fx");
  const std::vector<double>& fy = run.trace.column("fy");
  const std::vector<double>& fz = run.trace.column("fz");
  double peak = 0;  // N
  for (std::size_t k = 0; k < run.trace.rows(); ++k)
    peak = std::max(peak, std::sqrt(fx[k] * fx[k] + fy[k] * fy[k] + fz[k] * fz[k]));
  SupervisorLimits limits;
  limits.max_force = 0.8 * peak;
  std::size_t passes = SIZE_MAX;
  for (std::size_t k = 0; k < run.trace.rows() && passes == SIZE_MAX; ++k) {
    if (std::sqrt(fx[k] * fx[k] + fy[k] * fy[k] + fz[k] * fz[k]) > limits.max_force) passes = k;
  }
  const ReplayReport r =
      replay_trace(run.trace, test::load_scripted_skill(), limits, run.replay.string());
  ASSERT_TRUE(r.first);
  EXPECT_EQ(r.first->row, passes);  // the faulted cycle: the skill does not step in it
  EXPECT_EQ(r.replayed_rows, passes + 1);
  EXPECT_EQ(r.replayed_final_phase, "faulted");
}

// A robot that reported a fault (robot.fault: a UR's protective stop) in one recorded cycle: the
// replay's supervisor stops in that cycle, as the run's would have; a code that is no robot
// fault is refused at its line.
TEST(Replay, TheRobotsRecordedFaultStopsTheReplayInItsCycle) {
  RecordedRun run;
  const std::size_t k = run.row_of("insert") + 50;
  ASSERT_LT(k, run.trace.rows());
  auto& fault = run.trace.values[static_cast<std::size_t>(run.trace.index("robot.fault"))];
  for (std::size_t i = 0; i < k; ++i) ASSERT_EQ(fault[i], 0.0);
  for (std::size_t i = k; i < fault.size(); ++i)
    fault[i] = static_cast<double>(RobotFault::kProtectiveStop);
  const ReplayReport r =
      replay_trace(run.trace, test::load_scripted_skill(), SupervisorLimits(), run.replay.string());
  ASSERT_TRUE(r.first);
  EXPECT_EQ(r.first->row, k);
  EXPECT_EQ(r.replayed_rows, k + 1);
  EXPECT_EQ(r.replayed_final_phase, "faulted");
  fault[k] = 9;
  const std::string line = std::to_string(run.trace.row_lines.at(k));
  EXPECT_THROW(
      try { recorded_sensing(run.trace); } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  run.trace.path + ":" + line + ": robot.fault is 9, no robot fault (0 to 7)");
        throw;
      },
      std::runtime_error);
}

TEST(Replay, RefusesATraceThatLostRecordsOrHoldsNoSensing) {
  RecordedRun run;
  Trace gap = run.trace;
  gap.values[0][50] = 51;  // seq: record 50 lost
  const std::string line = std::to_string(gap.row_lines.at(50));
  EXPECT_THROW(
      try { recorded_sensing(gap); } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  run.trace.path + ":" + line +
                      ": seq jumps from 49 to 51: the run lost 1 record (its ring was full), the "
                      "cycles in the gap cannot be replayed");
        throw;
      },
      std::runtime_error);
  Trace repeated = run.trace;
  repeated.values[0][50] = 49;  // seq: row 49 written twice, not a loss
  EXPECT_THROW(
      try { recorded_sensing(repeated); } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  run.trace.path + ":" + line +
                      ": seq 49 after 49: rows repeated or out of order (the trace was edited or "
                      "joined), not a run's record");
        throw;
      },
      std::runtime_error);
  const Trace old = parse_trace("t,state,fx\n0,a,1\n", "old.csv");
  EXPECT_THROW(
      try { recorded_sensing(old); } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("old.csv: no column 'x'"), std::string::npos)
            << e.what();
        throw;
      },
      std::runtime_error);
}

}  // namespace
}  // namespace smp
