#include "smp/trace/trace_recorder.h"

#include <fmt/format.h>
#include <pthread.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <limits>
#include <stdexcept>

#include "smp/files/write_file.h"

namespace smp {
namespace {

constexpr const char* kAxes[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
constexpr const char* kWrenchAxes[] = {"fx", "fy", "fz", "tx", "ty", "tz"};

// The trace's column names, in the order of the header and of every row.
std::vector<std::string> column_names(
    const std::vector<std::pair<std::string, const double*>>& columns) {
  std::vector<std::string> names = {"seq", "t", "state", "phase", "events", "supervisor"};
  for (const char* group : {"cmd", "ref", "out"}) {
    for (const char* axis : kAxes) names.push_back(fmt::format("{}_{}", group, axis));
  }
  for (const char* axis : kWrenchAxes) names.emplace_back(axis);
  for (const char* axis : {"x", "y", "z"}) names.emplace_back(axis);
  for (const auto& [name, _] : columns) names.push_back(name);
  for (const std::string_view name : kRobotColumns) names.emplace_back(name);
  names.emplace_back(kRobotFaultColumn);
  return names;
}

std::string header_line(const std::vector<std::pair<std::string, const double*>>& columns) {
  std::string h;
  for (const std::string& name : column_names(columns)) h += (h.empty() ? "" : ",") + name;
  return h + "\n";
}

// Visits one record's cells in column_names' order: integer() for seq, robot.seq and
// robot.fault, time() for t (not while settling), text() for the text columns (state, phase,
// events, supervisor), number() for the others. `events` is a buffer for the events cell.
template <class Cells>
void visit_cells(const TraceRecord& r, const std::vector<std::string>& state_names,
                 const std::vector<std::string>& instance_names, std::string& events,
                 Cells& cells) {
  const auto phase = static_cast<CyclePhase>(r.phase);
  const bool settling = phase == CyclePhase::kSettling;
  cells.integer(r.seq);
  cells.time(r.t, settling);
  cells.text(settling ? std::string_view() : std::string_view(state_names[r.state]));
  cells.text(phase_name(phase));
  events.clear();
  for (std::uint8_t k = 0; k < r.event_count; ++k) {
    for (unsigned e = 0; e < static_cast<unsigned>(Event::kCount); ++e) {
      if ((r.event_bits[k] >> e) & 1u) {
        if (!events.empty()) events.push_back(' ');
        fmt::format_to(std::back_inserter(events), "{}.{}", instance_names[r.event_instance[k]],
                       event_name(static_cast<Event>(e)));
      }
    }
  }
  if (r.events_overflow) events += " ...";
  cells.text(events);
  const auto fault = static_cast<FaultKind>(r.fault);
  cells.text(fault != FaultKind::kNone ? fault_name(fault) : (r.holding ? "hold" : "ok"));
  for (const double* v : {r.v_cmd, r.v_ref, r.v_out, r.wrench}) {
    for (int i = 0; i < 6; ++i) cells.number(v[i]);
  }
  for (int i = 0; i < 3; ++i) cells.number(r.position[i]);
  for (std::uint32_t i = 0; i < r.columns; ++i) cells.number(r.extra[i]);
  cells.number(r.robot_t);
  for (int i = 0; i < 4; ++i) cells.number(r.orientation[i]);
  for (int i = 0; i < 6; ++i) cells.number(r.twist[i]);
  for (int i = 0; i < 6; ++i) cells.number(r.raw[i]);
  cells.number(r.stamp);
  cells.integer(r.sample_seq);
  cells.integer(r.robot_fault);
}

// The cells as one CSV row, appended to `out` with its newline.
class CsvCells {
 public:
  explicit CsvCells(std::string& out) : out_(out), to_(std::back_inserter(out)) {}
  ~CsvCells() { out_.push_back('\n'); }
  void integer(std::uint64_t v) { fmt::format_to(to_, "{}{}", comma(), v); }
  void time(double t, bool settling) {
    out_ += comma();
    if (!settling) fmt::format_to(to_, "{:.6f}", t);
  }
  void text(std::string_view s) { (out_ += comma()) += s; }
  void number(double v) { put(to_, v, comma()); }

 private:
  std::string_view comma() {
    const bool first = first_;
    first_ = false;
    return first ? "" : ",";
  }
  // A double as the shortest text that reads back to the same bits (NaN: an empty cell).
  static void put(std::back_insert_iterator<std::string> to, double v, std::string_view comma) {
    if (std::isnan(v))
      fmt::format_to(to, "{}", comma);
    else
      fmt::format_to(to, "{}{}", comma, v);
  }
  std::string& out_;
  std::back_insert_iterator<std::string> to_;
  bool first_ = true;
};

// The cells appended to a Trace's columns, as read_trace reads them back.
class TraceCells {
 public:
  explicit TraceCells(Trace& trace) : trace_(trace) {}
  void integer(std::uint64_t v) { trace_.values[i_++].push_back(static_cast<double>(v)); }
  void time(double t, bool settling) {
    trace_.values[i_++].push_back(settling ? std::numeric_limits<double>::quiet_NaN() : t);
  }
  void text(std::string_view s) {
    if (i_ == kStateColumn) trace_.states.emplace_back(s);
    trace_.text[i_].emplace_back(s);
    trace_.values[i_++].push_back(std::numeric_limits<double>::quiet_NaN());
  }
  void number(double v) { trace_.values[i_++].push_back(v); }

 private:
  static constexpr std::size_t kStateColumn = 2;  // seq, t, state
  Trace& trace_;
  std::size_t i_ = 0;
};

}  // namespace

TraceRecorder::TraceRecorder(const std::string& path, const skill::SkillMachine& skill,
                             std::vector<std::pair<std::string, const double*>> extra,
                             Options options)
    : TraceRecorder(&path, skill, std::move(extra), std::move(options)) {}

TraceRecorder::TraceRecorder(const skill::SkillMachine& skill,
                             std::vector<std::pair<std::string, const double*>> extra,
                             Options options)
    : TraceRecorder(nullptr, skill, std::move(extra), std::move(options)) {}

TraceRecorder::TraceRecorder(const std::string* path, const skill::SkillMachine& skill,
                             std::vector<std::pair<std::string, const double*>> extra,
                             Options options)
    : options_(std::move(options)), ring_(options_.capacity) {
  auto columns = skill.sensing_outputs();
  columns.insert(columns.end(), extra.begin(), extra.end());
  if (columns.size() > TraceRecord::kMaxColumns) {
    throw std::invalid_argument(fmt::format(
        "the trace has room for {} sensing outputs and extra columns, the skill needs {}",
        TraceRecord::kMaxColumns, columns.size()));
  }
  for (const auto& [_, value] : columns) columns_.push_back(value);
  for (const skill::StateDef& s : skill.definition().states) state_names_.push_back(s.name);
  for (const skill::InstanceDef& i : skill.definition().instances)
    instance_names_.push_back(i.name);
  if (path == nullptr) {
    in_memory_ = true;
    memory_.path = "<memory>";
    memory_.columns = column_names(columns);
    memory_.values.resize(memory_.columns.size());
    memory_.text.resize(memory_.columns.size());
    memory_.header = options_.header;
  } else {
    fd_ = ::open(path->c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) throw files::WriteError(files::write_error_text(*path, errno));
    std::string head;
    for (const std::string& line : options_.header) head += "# " + line + "\n";
    head += header_line(columns);
    write_whole(head);
  }
  writer_ = std::thread([this] { drain(); });
}

TraceRecorder::~TraceRecorder() { stop(); }

void TraceRecorder::record(const ControlCycle& cycle) noexcept {
  if (stopped_) return;
  const skill::SkillMachine& skill = cycle.skill();
  const Signals& bus = skill.bus();
  TraceRecord r;
  r.seq = seq_++;
  r.t = bus.t;  // not written for a settling row
  r.state = static_cast<std::uint32_t>(skill.state());
  r.columns = static_cast<std::uint32_t>(columns_.size());
  r.phase = static_cast<std::uint8_t>(cycle.phase());
  r.fault = static_cast<std::uint8_t>(cycle.supervisor().fault().kind);
  r.holding = cycle.supervisor().holding();
  if (cycle.skill_stepped()) {  // else the events are an earlier cycle's
    for (std::uint64_t m = skill.raised_instances(); m != 0; m &= m - 1) {
      const auto i = static_cast<std::size_t>(__builtin_ctzll(m));
      if (r.event_count == TraceRecord::kMaxEvents) {
        r.events_overflow = true;
        break;
      }
      r.event_instance[r.event_count] = static_cast<std::uint16_t>(i);
      r.event_bits[r.event_count++] = skill.raised(i).bits();
    }
  }
  const RobotState& read = cycle.robot_state();
  for (int i = 0; i < 6; ++i) {
    r.v_cmd[i] = skill.commanded().vector[i];
    r.v_ref[i] = skill.reference().vector[i];
    r.v_out[i] = cycle.written().vector[i];
    r.wrench[i] = bus.wrench.vector[i];
    r.twist[i] = read.twist.vector[i];
    r.raw[i] = read.wrench.wrench.vector[i];
  }
  for (int i = 0; i < 3; ++i) r.position[i] = read.task_T_tool.position[i];
  const Quat& q = read.task_T_tool.orientation;
  r.orientation[0] = q.w();
  r.orientation[1] = q.x();
  r.orientation[2] = q.y();
  r.orientation[3] = q.z();
  r.robot_t = read.t;
  r.stamp = read.wrench.stamp;
  r.sample_seq = read.wrench.seq;
  r.robot_fault = static_cast<std::uint8_t>(read.fault);
  for (std::size_t i = 0; i < columns_.size(); ++i) r.extra[i] = *columns_[i];
  ring_.try_push(r);
}

void TraceRecorder::stop() noexcept {
  if (stopped_) return;
  stopped_ = true;
  stop_.store(true, std::memory_order_release);
  if (writer_.joinable()) writer_.join();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Trace TraceRecorder::take_trace() { return std::move(memory_); }

void TraceRecorder::format(const TraceRecord& r, std::string& out) {
  CsvCells cells(out);
  visit_cells(r, state_names_, instance_names_, events_, cells);
}

void TraceRecorder::keep(const TraceRecord& r) {
  if (options_.memory_rows == TraceRows::kSkill &&
      static_cast<CyclePhase>(r.phase) == CyclePhase::kSettling)
    return;
  TraceCells cells(memory_);
  visit_cells(r, state_names_, instance_names_, events_, cells);
}

// One write of whole rows, or none: a write that fails part way (a full disk) is cut back to
// the last whole row and ends the writing; the error is kept for write_error().
bool TraceRecorder::write_whole(std::string_view text) noexcept {
  if (failed_.load(std::memory_order_relaxed)) return false;
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = n < 0 ? errno : ENOSPC;
      if (::ftruncate(fd_, static_cast<off_t>(bytes_)) != 0) error_ = errno;
      failed_.store(true, std::memory_order_release);  // publishes error_
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  bytes_ += text.size();
  return true;
}

// Pops every record, formats it, and writes the rows in one write per flush: when
// flush_records rows are waiting or flush_period has passed since the last write; polls the
// ring every millisecond when it is empty. On stop: what is left, then the last write.
void TraceRecorder::drain() {
  sigset_t all;  // signals go to the run's thread, whose handler asks the cycle to stop
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, nullptr);
  using Clock = std::chrono::steady_clock;
  std::string rows;
  std::size_t waiting = 0;
  auto last = Clock::now();
  const auto write_out = [&] {
    if (write_whole(rows)) written_.fetch_add(waiting, std::memory_order_acq_rel);
    rows.clear();
    waiting = 0;
    last = Clock::now();
  };
  TraceRecord r;
  for (;;) {
    const bool stopping = stop_.load(std::memory_order_acquire);  // before the last look
    bool any = false;
    while (waiting < options_.flush_records && ring_.try_pop(r)) {
      if (in_memory_)
        keep(r);
      else
        format(r, rows);
      ++waiting;
      any = true;
    }
    if (waiting >= options_.flush_records ||
        (waiting > 0 && Clock::now() - last >= options_.flush_period))
      write_out();
    if (stopping && !any) break;
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  write_out();
}

}  // namespace smp
