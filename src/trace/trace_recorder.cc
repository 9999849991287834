#include "smp/trace/trace_recorder.h"

#include <fmt/format.h>
#include <pthread.h>

#include <cmath>
#include <csignal>
#include <stdexcept>

namespace smp {
namespace {

std::string header_line(const std::vector<std::pair<std::string, const double*>>& columns) {
  std::string h = "seq,t,state";
  for (const char* group : {"cmd", "ref"}) {
    for (const char* axis : {"vx", "vy", "vz", "wx", "wy", "wz"})
      h += fmt::format(",{}_{}", group, axis);
  }
  h += ",fx,fy,fz,tx,ty,tz,x,y,z";
  for (const auto& [name, _] : columns) h += "," + name;
  return h + "\n";
}

}  // namespace

TraceRecorder::TraceRecorder(const std::string& path, const SkillMachine& skill,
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
  for (const StateDef& s : skill.definition().states) state_names_.push_back(s.name);
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw std::runtime_error("cannot write the trace " + path);
  std::setvbuf(file_, nullptr, _IONBF, 0);  // each flush is one write of whole rows
  std::string head;
  for (const std::string& line : options_.header) head += "# " + line + "\n";
  head += header_line(columns);
  if (std::fwrite(head.data(), 1, head.size(), file_) != head.size()) failed_ = true;
  writer_ = std::thread([this] { drain(); });
}

TraceRecorder::~TraceRecorder() { stop(); }

void TraceRecorder::record(const ControlCycle& cycle) noexcept {
  if (stopped_ || cycle.phase() == CyclePhase::kSettling) return;
  const SkillMachine& skill = cycle.skill();
  const Signals& bus = skill.bus();
  TraceRecord r;
  r.seq = seq_++;
  r.t = bus.t;
  r.state = static_cast<std::uint32_t>(skill.state());
  r.columns = static_cast<std::uint32_t>(columns_.size());
  for (int i = 0; i < 6; ++i) {
    r.v_cmd[i] = skill.commanded().vector[i];
    r.v_ref[i] = skill.reference().vector[i];
    r.wrench[i] = bus.wrench.vector[i];
  }
  for (int i = 0; i < 3; ++i) r.position[i] = bus.task_T_tool.position[i];
  for (std::size_t i = 0; i < columns_.size(); ++i) r.extra[i] = *columns_[i];
  ring_.try_push(r);
}

void TraceRecorder::stop() noexcept {
  if (stopped_) return;
  stopped_ = true;
  stop_.store(true, std::memory_order_release);
  if (writer_.joinable()) writer_.join();
  std::fclose(file_);
  file_ = nullptr;
}

void TraceRecorder::format(const TraceRecord& r, std::string& out) const {
  auto to = std::back_inserter(out);
  fmt::format_to(to, "{},{:.6f},{}", r.seq, r.t, state_names_[r.state]);
  for (const double* v : {r.v_cmd, r.v_ref, r.wrench}) {
    for (int i = 0; i < 6; ++i) fmt::format_to(to, ",{:.9g}", v[i]);
  }
  for (int i = 0; i < 3; ++i) fmt::format_to(to, ",{:.9g}", r.position[i]);
  for (std::uint32_t i = 0; i < r.columns; ++i) {
    if (std::isnan(r.extra[i]))
      out.push_back(',');
    else
      fmt::format_to(to, ",{:.9g}", r.extra[i]);
  }
  out.push_back('\n');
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
    if (!rows.empty() && std::fwrite(rows.data(), 1, rows.size(), file_) != rows.size())
      failed_.store(true, std::memory_order_release);
    written_.fetch_add(waiting, std::memory_order_acq_rel);
    rows.clear();
    waiting = 0;
    last = Clock::now();
  };
  TraceRecord r;
  for (;;) {
    const bool stopping = stop_.load(std::memory_order_acquire);  // before the last look
    bool any = false;
    while (waiting < options_.flush_records && ring_.try_pop(r)) {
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
