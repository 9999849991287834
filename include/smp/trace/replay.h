#pragma once
// A recorded run played again without the robot or the simulator (`smp replay`, docs/trace.md):
// what RobotIo::read returned at every cycle of the run (the trace's x y z and robot.* columns,
// settling cycles included) is fed to a fresh sensing chain, skill machine and supervisor, cycle
// by cycle, and the replay's own trace is compared with the recorded one cell by cell. With the
// same skill on the same build the two are bit-identical (every number is written as the
// shortest text that reads back to the same double). With retuned parameters the report says
// where the replay departs; from there on the recorded sensing no longer answers the replay's
// commands (the loop is open), so what follows is what the skill would have decided on the
// recorded contact, not what the robot would have felt.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "smp/control/supervisor.h"
#include "smp/robot/robot_io.h"
#include "smp/skill/definition.h"
#include "smp/trace/trace_reader.h"

namespace smp {

// One RobotState per row of a trace read with TraceRows::kAll.
// @throw std::runtime_error naming the trace when a column of the recorded sensing is missing
// (a trace older than the robot.* columns), or when `seq` has a gap (the run's ring lost
// records: the cycles in it cannot be replayed).
std::vector<RobotState> recorded_sensing(const Trace& trace);

// A state change seen in a trace's `state` column (the first skill row is a start, from "").
struct TraceTransition {
  std::size_t row = 0;  // of the trace read with TraceRows::kAll
  double t = 0.0;       // s, skill time
  std::string from, to;
  std::string events;  // the `events` cell of that row: what fired it is among them
};
std::vector<TraceTransition> trace_transitions(const Trace& trace);

struct ReplayDifference {
  std::size_t row = 0;  // of the trace read with TraceRows::kAll
  double t = 0.0;       // s, skill time (NaN while settling)
  std::string column;
  std::string recorded, replayed;  // the two cells as the traces hold them
};

struct ReplayReport {
  std::size_t recorded_rows = 0, replayed_rows = 0;
  std::vector<std::string> compared;      // columns both traces have
  std::vector<std::string> not_compared;  // recorded columns the replay has not (truth.*)
  std::vector<std::string> replay_only;   // replayed columns the recording has not
  std::size_t differing_rows = 0;         // rows (of the shorter trace) with any difference
  std::size_t differing_cells = 0;
  std::optional<ReplayDifference> first;          // the first difference, in row then column order
  std::optional<ReplayDifference> first_command;  // ... in what was written (out_*)
  std::vector<TraceTransition> recorded_transitions, replayed_transitions;
  std::string replayed_final_phase;    // the replay's last `phase`
  bool recorded_last_row_cut = false;  // the recording's last row was cut (left out)

  bool identical() const noexcept {
    return !first && recorded_rows == replayed_rows && replay_only.empty();
  }
};

// Runs `skill` on the recorded sensing of `recorded` (read with TraceRows::kAll) under the
// supervisor's `limits`, for as many cycles as the recording has or until the replay ends
// itself; writes the replay's trace to replay_path (its header: `header`), reads it back and
// compares it with the recording. @throw what recorded_sensing, SkillMachine, the supervisor
// and TraceRecorder throw for a bad trace, skill, limits or path.
ReplayReport replay_trace(const Trace& recorded, skill::SkillDefinition skill,
                          const SupervisorLimits& limits, const std::string& replay_path,
                          std::vector<std::string> header = {});
// The same on the trace at recorded_path, streamed (trace_stream.h): twice, once to replay it and
// once beside the replay's trace to compare them; in memory bounded by a few rows and the
// recorder's ring, whatever the trace's length (a robot's run of hours).
ReplayReport replay_trace_file(const std::string& recorded_path, skill::SkillDefinition skill,
                               const SupervisorLimits& limits, const std::string& replay_path,
                               std::vector<std::string> header = {});

}  // namespace smp
