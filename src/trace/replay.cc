#include "smp/trace/replay.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "smp/control/cycle.h"
#include "smp/skill/machine.h"
#include "smp/skill/sensing_chain.h"
#include "smp/trace/trace_recorder.h"
#include "smp/trace/trace_stream.h"

namespace smp {
namespace {

// A trace's rows one at a time: streamed from its file, or from a Trace in memory.
struct Rows {
  std::string path;
  std::vector<std::string> columns;
  std::function<bool(TraceRow&)> next;
  std::function<bool()> last_row_cut = [] { return false; };
};
using OpenRows = std::function<Rows()>;

Rows rows_of(const Trace& trace) {
  Rows r{trace.path, trace.columns, {}, [&trace] { return trace.last_row_cut; }};
  const int phase = trace.index("phase");
  r.next = [&trace, phase, k = std::size_t{0}](TraceRow& row) mutable {
    if (k >= trace.rows()) return false;
    row.line = k < trace.row_lines.size() ? trace.row_lines[k] : 0;
    row.values.resize(trace.columns.size());
    row.text.resize(trace.columns.size());
    for (std::size_t i = 0; i < trace.columns.size(); ++i) {
      row.values[i] = trace.values[i][k];
      row.text[i] = trace.text[i].empty() ? std::string() : trace.text[i][k];
    }
    row.settling = phase >= 0 && row.text[static_cast<std::size_t>(phase)] == "settling";
    ++k;
    return true;
  };
  return r;
}

Rows rows_of_file(const std::string& path) {
  auto stream = std::make_shared<TraceStream>(path, TraceRows::kAll);
  Rows r{stream->path(), stream->columns(), {}, [stream] { return stream->last_row_cut(); }};
  r.next = [stream](TraceRow& row) { return stream->next(row); };
  return r;
}

int column_of(const std::vector<std::string>& columns, std::string_view name) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

// Where the recorded sensing is: x y z, then kRobotColumns in their order; and `seq`.
struct SensingColumns {
  std::array<std::size_t, 3 + kRobotColumns.size()> at{};
  int seq = -1;
  int robot_fault = -1;  // robot.fault, where the trace has it
};

SensingColumns sensing_columns(const Rows& rows) {
  SensingColumns c;
  std::size_t n = 0;
  const auto need = [&](std::string_view column) {
    const int i = column_of(rows.columns, column);
    if (i < 0) {
      throw std::runtime_error(fmt::format(
          "{}: no column '{}': the trace does not hold the recorded sensing (a trace from an "
          "older smp cannot be replayed)",
          rows.path, column));
    }
    c.at[n++] = static_cast<std::size_t>(i);
  };
  for (const std::string_view name : {"x", "y", "z"}) need(name);
  for (const std::string_view name : kRobotColumns) need(name);
  c.seq = column_of(rows.columns, "seq");
  c.robot_fault = column_of(rows.columns, kRobotFaultColumn);
  return c;
}

RobotState sensing_of(const TraceRow& row, const SensingColumns& c, const std::string& path) {
  const auto v = [&](std::size_t i) { return row.values[c.at[i]]; };
  RobotState s;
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
  if (c.robot_fault >= 0) {
    const double code = row.values[static_cast<std::size_t>(c.robot_fault)];
    if (!(code >= 0 && code <= static_cast<double>(RobotFault::kConnectionLost)) ||
        code != std::floor(code))
      throw std::runtime_error(fmt::format("{}:{}: {} is {}, no robot fault (0 to {})", path,
                                           row.line, kRobotFaultColumn, code,
                                           static_cast<int>(RobotFault::kConnectionLost)));
    s.fault = static_cast<RobotFault>(static_cast<std::uint8_t>(code));
  }
  return s;
}

// The run's `seq` must count 0, 1, 2, ... with no gap or repeat: a lost record cannot be
// replayed. Checked row by row, k the row's index.
void check_seq(const Rows& rows, const SensingColumns& c, const TraceRow& row, std::size_t k,
               double& previous) {
  if (c.seq < 0) return;
  const double seq = row.values[static_cast<std::size_t>(c.seq)];
  if (k == 0) {
    if (seq != 0.0) {
      throw std::runtime_error(fmt::format(
          "{}: the first row has seq {}: the settling rows are missing (read the trace with "
          "TraceRows::kAll)",
          rows.path, seq));
    }
    previous = seq;
    return;
  }
  if (seq == static_cast<double>(k)) {
    previous = seq;
    return;
  }
  // FILE:LINE of the row, where the reader kept it (a trace built in memory has no lines).
  const std::string at = row.line > 0 ? fmt::format("{}:{}", rows.path, row.line)
                                      : fmt::format("{}: row {}", rows.path, k + 1);
  if (std::isnan(seq)) throw std::runtime_error(fmt::format("{}: the row has no seq", at));
  if (seq > previous + 1.0) {
    const double lost = seq - previous - 1.0;
    throw std::runtime_error(fmt::format(
        "{}: seq jumps from {} to {}: the run lost {} record{} (its ring was full), the "
        "cycles in the gap cannot be replayed",
        at, previous, seq, lost, lost == 1.0 ? "" : "s"));
  }
  throw std::runtime_error(fmt::format(
      "{}: seq {} after {}: rows repeated or out of order (the trace was edited or joined), "
      "not a run's record",
      at, seq, previous));
}

// The state changes of a trace, row by row.
class Transitions {
 public:
  explicit Transitions(const std::vector<std::string>& columns)
      : t_(column_of(columns, "t")),
        state_(column_of(columns, "state")),
        events_(column_of(columns, "events")) {}
  void see(std::size_t k, const TraceRow& row) {
    if (row.settling) return;
    const std::string& state = row.text[static_cast<std::size_t>(state_)];
    if (started_ && state == last_) return;
    out.push_back({k, row.values[static_cast<std::size_t>(t_)], started_ ? last_ : std::string(),
                   state,
                   events_ >= 0 ? row.text[static_cast<std::size_t>(events_)] : std::string()});
    last_ = state;
    started_ = true;
  }
  std::vector<TraceTransition> out;

 private:
  int t_, state_, events_;
  std::string last_;
  bool started_ = false;
};

bool same_bits(double a, double b) noexcept {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

std::string cell(const TraceRow& row, std::size_t column, bool text) {
  if (text) return row.text[column];
  const double v = row.values[column];
  return std::isnan(v) ? std::string() : fmt::format("{}", v);
}

// Serves one recorded state at a time; write() keeps the command and moves nothing.
class StreamedRobot final : public RobotIo {
 public:
  void read(RobotState& s) noexcept override { s = state; }
  void write(const Twist&) noexcept override {}
  RobotState state;
};

ReplayReport replay(const OpenRows& open, skill::SkillDefinition skill,
                    const SupervisorLimits& limits, const std::string& replay_path,
                    std::vector<std::string> header) {
  // Pass 1: the recorded sensing, row by row, into the skill's cycle; its trace to the file.
  {
    Rows recorded = open();
    const SensingColumns sc = sensing_columns(recorded);
    skill::SensingChain chain(skill.sensing);
    skill::SkillMachine machine(std::move(skill));
    StreamedRobot robot;
    ControlCycle cycle(robot, chain, machine, kDefaultMaxSettle, limits);
    TraceRecorder::Options options;
    options.header = std::move(header);
    options.capacity = 4096;  // records: the replay waits for the writer, none is dropped
    TraceRecorder trace(replay_path, machine, {}, options);
    TraceRow row;
    std::size_t k = 0;
    double previous = 0.0;
    while (recorded.next(row)) {
      check_seq(recorded, sc, row, k++, previous);
      robot.state = sensing_of(row, sc, recorded.path);
      cycle.step();
      trace.record(cycle);
      // Not real time: wait for the writer rather than fill its ring (none is ever dropped).
      while (trace.records() - trace.written() > options.capacity / 2 && !trace.write_failed())
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      if (cycle.ended()) break;
    }
    if (k == 0) throw std::runtime_error(recorded.path + ": the trace has no rows");
    trace.stop();
    if (trace.write_failed())
      throw std::runtime_error("cannot write the replay's trace " + replay_path);
  }

  // Pass 2: the recording and the replay's trace side by side, cell by cell.
  Rows recorded = open();
  const SensingColumns sc = sensing_columns(recorded);
  Rows replayed = rows_of_file(replay_path);
  ReplayReport r;
  std::vector<std::tuple<std::size_t, std::size_t, bool>> pairs;  // recorded, replayed, text
  for (std::size_t i = 0; i < recorded.columns.size(); ++i) {
    const int j = column_of(replayed.columns, recorded.columns[i]);
    if (j < 0) {
      r.not_compared.push_back(recorded.columns[i]);
      continue;
    }
    r.compared.push_back(recorded.columns[i]);
    pairs.emplace_back(i, static_cast<std::size_t>(j), is_text_column(recorded.columns[i]));
  }
  for (const std::string& c : replayed.columns)
    if (column_of(recorded.columns, c) < 0) r.replay_only.push_back(c);
  const std::size_t t_col = static_cast<std::size_t>(column_of(recorded.columns, "t"));
  const int phase = column_of(replayed.columns, "phase");
  Transitions recorded_transitions(recorded.columns), replayed_transitions(replayed.columns);
  TraceRow a, b;
  double previous = 0.0;
  bool more_a = recorded.next(a), more_b = replayed.next(b);
  for (std::size_t k = 0; more_a || more_b; ++k) {
    if (more_a) {
      check_seq(recorded, sc, a, k, previous);
      recorded_transitions.see(k, a);
      ++r.recorded_rows;
    }
    if (more_b) {
      replayed_transitions.see(k, b);
      ++r.replayed_rows;
      if (phase >= 0) r.replayed_final_phase = b.text[static_cast<std::size_t>(phase)];
    }
    if (more_a && more_b) {
      bool row_differs = false;
      for (const auto& [i, j, text] : pairs) {
        const bool same = text ? a.text[i] == b.text[j] : same_bits(a.values[i], b.values[j]);
        if (same) continue;
        ++r.differing_cells;
        row_differs = true;
        const ReplayDifference d{k, a.values[t_col], recorded.columns[i], cell(a, i, text),
                                 cell(b, j, text)};
        if (!r.first) r.first = d;
        if (!r.first_command && recorded.columns[i].starts_with("out_")) r.first_command = d;
      }
      if (row_differs) ++r.differing_rows;
    }
    if (more_a) more_a = recorded.next(a);
    if (more_b) more_b = replayed.next(b);
  }
  r.recorded_last_row_cut = recorded.last_row_cut();
  r.recorded_transitions = std::move(recorded_transitions.out);
  r.replayed_transitions = std::move(replayed_transitions.out);
  return r;
}

}  // namespace

std::vector<RobotState> recorded_sensing(const Trace& trace) {
  Rows rows = rows_of(trace);
  const SensingColumns sc = sensing_columns(rows);
  std::vector<RobotState> out;
  out.reserve(trace.rows());
  TraceRow row;
  double previous = 0.0;
  for (std::size_t k = 0; rows.next(row); ++k) {
    check_seq(rows, sc, row, k, previous);
    out.push_back(sensing_of(row, sc, rows.path));
  }
  return out;
}

std::vector<TraceTransition> trace_transitions(const Trace& trace) {
  Rows rows = rows_of(trace);
  Transitions transitions(rows.columns);
  TraceRow row;
  for (std::size_t k = 0; rows.next(row); ++k) transitions.see(k, row);
  return std::move(transitions.out);
}

ReplayReport replay_trace(const Trace& recorded, skill::SkillDefinition skill,
                          const SupervisorLimits& limits, const std::string& replay_path,
                          std::vector<std::string> header) {
  return replay([&] { return rows_of(recorded); }, std::move(skill), limits, replay_path,
                std::move(header));
}

ReplayReport replay_trace_file(const std::string& recorded_path, skill::SkillDefinition skill,
                               const SupervisorLimits& limits, const std::string& replay_path,
                               std::vector<std::string> header) {
  return replay([&] { return rows_of_file(recorded_path); }, std::move(skill), limits, replay_path,
                std::move(header));
}

}  // namespace smp
