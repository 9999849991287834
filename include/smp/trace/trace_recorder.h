#pragma once
// The run's trace through a ring: the cycle side, record(), copies the cycle's values into a
// TraceRecord and pushes it into a preallocated RecordRing (noexcept, no allocation, lock, I/O
// or formatting); a writer thread started here drains the ring and writes the CSV rows
// (docs/trace.md), one per cycle with `seq` first. The writer flushes whole rows
// at least every flush_period or flush_records records, so a run killed outright leaves a trace
// that reads back complete up to its last flush. Records the ring had no room for are dropped,
// counted (dropped()), and visible as a gap in `seq`. A write that fails (a full disk) leaves the
// file cut back to its last whole row; written() says how many rows it holds. Without a file,
// the writer thread keeps the rows in memory instead, as read_trace would give them back
// (take_trace()): the same columns and values, `t` unrounded.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "smp/control/cycle.h"
#include "smp/trace/record_ring.h"
#include "smp/trace/trace_reader.h"

namespace smp {

// The columns, last in every row, that hold what RobotIo::read returned besides the position
// (`x y z`): what a replay (trace/replay.h) serves again. docs/trace.md gives their units.
inline constexpr std::array<std::string_view, 19> kRobotColumns = {
    "robot.t",  "robot.qw", "robot.qx", "robot.qy", "robot.qz", "robot.vx", "robot.vy",
    "robot.vz", "robot.wx", "robot.wy", "robot.wz", "robot.fx", "robot.fy", "robot.fz",
    "robot.tx", "robot.ty", "robot.tz", "robot.stamp", "robot.seq"};
// The last column: RobotState::fault's code (0 none, robot/robot_io.h's RobotFault), so that a
// replay sees a robot's stop where the run did. Optional to a replay (older traces lack it).
inline constexpr std::string_view kRobotFaultColumn = "robot.fault";

struct TraceRecorderOptions {
  std::size_t capacity = 16384;  // records (1 kHz: 16 s of cycles the writer may fall behind)
  std::chrono::milliseconds flush_period{100};  // the longest a written row waits in memory
  std::size_t flush_records = 1000;             // or this many rows, whichever comes first
  std::vector<std::string> header;              // comment lines, written as "# LINE"
  TraceRows memory_rows = TraceRows::kSkill;    // the rows a recorder without a file keeps
};

class TraceRecorder {
 public:
  using Options = TraceRecorderOptions;

  // Setup: opens the file, writes the header and starts the writer thread. Extra columns:
  // (name, pointer read at every record, on the cycle's thread). @throw std::runtime_error if
  // the file cannot be opened; std::invalid_argument if the sensing outputs and extra columns
  // are more than TraceRecord::kMaxColumns, or options.capacity is 0.
  TraceRecorder(const std::string& path, const skill::SkillMachine& skill,
                std::vector<std::pair<std::string, const double*>> extra = {},
                Options options = Options());
  // The same without a file: the rows are kept in memory (take_trace()), options.header as the
  // trace's header; the flush options do not apply.
  explicit TraceRecorder(const skill::SkillMachine& skill,
                         std::vector<std::pair<std::string, const double*>> extra = {},
                         Options options = Options());
  ~TraceRecorder();  // stop()
  TraceRecorder(const TraceRecorder&) = delete;
  TraceRecorder& operator=(const TraceRecorder&) = delete;

  // The cycle's thread: one record per cycle, settling cycles included; after stop() nothing
  // more is recorded. No allocation, lock, I/O or exception.
  void record(const ControlCycle& cycle) noexcept;

  // The cycle's thread: drains the ring, writes and flushes every row, closes the file, joins
  // the writer. Idempotent.
  void stop() noexcept;

  std::uint64_t records() const noexcept { return seq_; }             // recorded (seq's next value)
  std::uint64_t dropped() const noexcept { return ring_.dropped(); }  // lost to a full ring
  // Rows on disk, all whole: after a failed write the file is cut back to the last whole row.
  std::uint64_t written() const noexcept { return written_.load(std::memory_order_acquire); }
  bool write_failed() const noexcept { return failed_.load(std::memory_order_acquire); }
  // The errno of the failed write (ENOSPC for a full disk); 0 while writing succeeds.
  int write_error() const noexcept { return write_failed() ? error_ : 0; }

  // Setup, after stop(): the rows a recorder without a file kept (options.memory_rows of them),
  // path "<memory>", no row_lines; empty for a recorder with a file. Moves them out.
  Trace take_trace();

 private:
  void drain();  // the writer thread
  TraceRecorder(const std::string* path, const skill::SkillMachine& skill,
                std::vector<std::pair<std::string, const double*>> extra, Options options);
  void format(const TraceRecord& r, std::string& out);
  void keep(const TraceRecord& r);                   // the writer thread, without a file
  bool write_whole(std::string_view text) noexcept;  // the writer thread (and the constructor)

  int fd_ = -1;
  std::uint64_t bytes_ = 0;  // bytes of whole rows (and the header) in the file
  int error_ = 0;            // errno of the failed write, published by failed_
  std::vector<const double*> columns_;  // sensing outputs, then extra (the cycle's thread)
  std::vector<std::string> state_names_;
  std::vector<std::string> instance_names_;
  std::string events_;  // the writer thread's: one record's events cell
  bool in_memory_ = false;
  Trace memory_;  // the rows kept without a file (the writer thread's until stop())
  Options options_;
  RecordRing ring_;
  std::uint64_t seq_ = 0;
  bool stopped_ = false;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> written_{0};
  std::atomic<bool> failed_{false};
  std::thread writer_;
};

}  // namespace smp
