#include "smp/trace/replay.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "smp/control/cycle.h"
#include "smp/skill/machine.h"
#include "smp/skill/sensing_chain.h"
#include "smp/trace/trace_recorder.h"

namespace smp {
namespace {

const std::vector<double>& need(const Trace& trace, std::string_view column) {
  if (!trace.has(column)) {
    throw std::runtime_error(fmt::format(
        "{}: no column '{}': the trace does not hold the recorded sensing (a trace from an "
        "older smp cannot be replayed)",
        trace.path, column));
  }
  return trace.column(column);
}

bool same_bits(double a, double b) noexcept {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

std::string cell(const Trace& trace, std::size_t column, std::size_t row) {
  if (!trace.text[column].empty()) return trace.text[column][row];
  const double v = trace.values[column][row];
  return std::isnan(v) ? std::string() : fmt::format("{}", v);
}

}  // namespace

std::vector<RobotState> recorded_sensing(const Trace& trace) {
  std::vector<const std::vector<double>*> c;  // x y z, then kRobotColumns in their order
  for (const std::string_view n : {"x", "y", "z"}) c.push_back(&need(trace, n));
  for (const std::string_view n : kRobotColumns) c.push_back(&need(trace, n));
  if (trace.has("seq")) {
    const std::vector<double>& seq = trace.column("seq");
    if (!seq.empty() && seq[0] != 0.0) {
      throw std::runtime_error(fmt::format(
          "{}: the first row has seq {}: the settling rows are missing (read the trace with "
          "TraceRows::kAll)",
          trace.path, seq[0]));
    }
    for (std::size_t k = 1; k < seq.size(); ++k) {
      if (seq[k] == static_cast<double>(k)) continue;
      // FILE:LINE of the row, where the reader kept it (a trace built in memory has no lines).
      const std::string at = k < trace.row_lines.size()
                                 ? fmt::format("{}:{}", trace.path, trace.row_lines[k])
                                 : fmt::format("{}: row {}", trace.path, k + 1);
      if (std::isnan(seq[k])) throw std::runtime_error(fmt::format("{}: the row has no seq", at));
      if (seq[k] > seq[k - 1] + 1.0) {
        const double lost = seq[k] - seq[k - 1] - 1.0;
        throw std::runtime_error(fmt::format(
            "{}: seq jumps from {} to {}: the run lost {} record{} (its ring was full), the "
            "cycles in the gap cannot be replayed",
            at, seq[k - 1], seq[k], lost, lost == 1.0 ? "" : "s"));
      }
      throw std::runtime_error(fmt::format(
          "{}: seq {} after {}: rows repeated or out of order (the trace was edited or joined), "
          "not a run's record",
          at, seq[k], seq[k - 1]));
    }
  }
  std::vector<RobotState> out(trace.rows());
  for (std::size_t k = 0; k < out.size(); ++k) {
    RobotState& s = out[k];
    const auto v = [&](std::size_t i) { return (*c[i])[k]; };
    s.task_T_tool.position = Vec3(v(0), v(1), v(2));
    s.t = v(3);
    // As recorded, not normalized again: a replay must see the same bits.
    s.task_T_tool.orientation = Quat(v(4), v(5), v(6), v(7));
    for (int i = 0; i < 6; ++i) {
      s.twist.vector[i] = v(8 + static_cast<std::size_t>(i));
      s.wrench.wrench.vector[i] = v(14 + static_cast<std::size_t>(i));
    }
    s.wrench.stamp = v(20);
    s.wrench.seq = static_cast<std::uint64_t>(v(21));
  }
  return out;
}

std::vector<TraceTransition> trace_transitions(const Trace& trace) {
  std::vector<TraceTransition> out;
  const int phase = trace.index("phase");
  const int events = trace.index("events");
  const std::vector<double>& t = trace.column("t");
  std::string last;
  bool started = false;
  for (std::size_t k = 0; k < trace.rows(); ++k) {
    if (phase >= 0 && trace.text[static_cast<std::size_t>(phase)][k] == "settling") continue;
    const std::string& state = trace.states[k];
    if (started && state == last) continue;
    out.push_back({k, t[k], started ? last : std::string(), state,
                   events >= 0 ? trace.text[static_cast<std::size_t>(events)][k] : std::string()});
    last = state;
    started = true;
  }
  return out;
}

ReplayReport replay_trace(const Trace& recorded, SkillDefinition skill,
                          const SupervisorLimits& limits, const std::string& replay_path,
                          std::vector<std::string> header) {
  const std::vector<RobotState> sensing = recorded_sensing(recorded);
  if (sensing.empty()) throw std::runtime_error(recorded.path + ": the trace has no rows");

  SensingChain chain(skill.sensing);
  SkillMachine machine(std::move(skill));
  RecordedRobot robot(sensing);
  ControlCycle cycle(robot, chain, machine, kDefaultMaxSettle, limits);
  TraceRecorder::Options options;
  options.header = std::move(header);
  options.capacity = sensing.size() + 1;  // the whole replay fits: none is ever dropped
  {
    TraceRecorder trace(replay_path, machine, {}, std::move(options));
    while (!robot.exhausted()) {
      cycle.step();
      trace.record(cycle);
      robot.next();
      if (cycle.ended()) break;
    }
    trace.stop();
    if (trace.write_failed()) throw std::runtime_error("cannot write the replay's trace " + replay_path);
  }

  const Trace replayed = read_trace(replay_path, TraceRows::kAll);
  ReplayReport r;
  r.recorded_rows = recorded.rows();
  r.replayed_rows = replayed.rows();
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (recorded, replayed) column
  for (std::size_t i = 0; i < recorded.columns.size(); ++i) {
    const int j = replayed.index(recorded.columns[i]);
    if (j < 0) {
      r.not_compared.push_back(recorded.columns[i]);
      continue;
    }
    r.compared.push_back(recorded.columns[i]);
    pairs.emplace_back(i, static_cast<std::size_t>(j));
  }
  for (const std::string& c : replayed.columns) {
    if (!recorded.has(c)) r.replay_only.push_back(c);
  }
  const std::vector<double>& t = recorded.column("t");
  const std::size_t rows = std::min(r.recorded_rows, r.replayed_rows);
  for (std::size_t k = 0; k < rows; ++k) {
    bool row_differs = false;
    for (const auto& [i, j] : pairs) {
      const bool text = !recorded.text[i].empty();
      const bool same = text ? recorded.text[i][k] == replayed.text[j][k]
                             : same_bits(recorded.values[i][k], replayed.values[j][k]);
      if (same) continue;
      ++r.differing_cells;
      row_differs = true;
      const ReplayDifference d{k, t[k], recorded.columns[i], cell(recorded, i, k), cell(replayed, j, k)};
      if (!r.first) r.first = d;
      if (!r.first_command && recorded.columns[i].starts_with("out_")) r.first_command = d;
    }
    if (row_differs) ++r.differing_rows;
  }
  r.recorded_transitions = trace_transitions(recorded);
  r.replayed_transitions = trace_transitions(replayed);
  if (replayed.has("phase") && replayed.rows() > 0)
    r.replayed_final_phase = replayed.text_column("phase").back();
  return r;
}

}  // namespace smp
