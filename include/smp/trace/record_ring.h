#pragma once
// A preallocated single-producer, single-consumer ring of trace records: the control cycle
// pushes (noexcept, lock-free, allocation-free, never blocks), the trace's writer thread pops.
// A push into a full ring drops the record and counts it (dropped()): the loss is never silent.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>

namespace smp {

// One control cycle as the trace records it: fixed-size, no pointers, no strings. What the
// cycle read from the robot is recorded whole, so that the run can be replayed (trace/replay.h).
struct TraceRecord {
  static constexpr std::size_t kMaxColumns = 64;  // sensing outputs + caller's (truth) columns
  static constexpr std::size_t kMaxEvents = 8;    // instances raising events in one cycle

  std::uint64_t seq = 0;           // 0, 1, 2, ... one per record, dropped ones included
  double t = 0.0;                  // s, skill time (not written while settling)
  std::uint32_t state = 0;         // the skill state's index (SkillDefinition::states)
  std::uint32_t columns = 0;       // how many of `extra` are used
  std::uint8_t phase = 0;          // CyclePhase
  std::uint8_t fault = 0;          // FaultKind: the supervisor's latched fault (0: none)
  bool holding = false;            // the supervisor holds still on stale data
  std::uint8_t event_count = 0;    // instances in event_instance/event_bits
  bool events_overflow = false;    // more instances raised events than kMaxEvents
  std::uint16_t event_instance[kMaxEvents] = {};  // the instance that raised ...
  std::uint32_t event_bits[kMaxEvents] = {};      // ... these events (EventSet::bits)
  double v_cmd[6] = {};            // m/s, rad/s, tool frame: the skill's commanded twist
  double v_ref[6] = {};            // m/s, rad/s, tool frame: after accommodation
  double v_out[6] = {};            // m/s, rad/s, tool frame: written to the robot (supervised)
  double wrench[6] = {};           // N, N m, tool frame: the conditioned wrench
  double position[3] = {};         // m, task frame: the tool's position (as read)
  // What RobotIo::read returned this cycle (with position, the whole RobotState):
  double robot_t = 0.0;            // s, robot clock
  double orientation[4] = {};      // task_T_tool's quaternion w, x, y, z
  double twist[6] = {};            // m/s, rad/s, tool frame: measured
  double raw[6] = {};              // N, N m, tool frame: the sensor's raw wrench
  double stamp = 0.0;              // s, robot clock: when the sensor took it
  std::uint64_t sample_seq = 0;    // the sensor's sample counter
  std::uint8_t robot_fault = 0;    // RobotFault: the robot's own stop or a lost link (0: none)
  double extra[kMaxColumns] = {};  // the sensing outputs, then the caller's columns (NaN: empty)
};
static_assert(std::is_trivially_copyable_v<TraceRecord>);

class RecordRing {
 public:
  // Setup: @throw std::invalid_argument if capacity is 0.
  explicit RecordRing(std::size_t capacity);
  RecordRing(const RecordRing&) = delete;
  RecordRing& operator=(const RecordRing&) = delete;

  // Producer thread only. False (and counted in dropped()) when the ring is full.
  bool try_push(const TraceRecord& r) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_seen_ == capacity_) {
      tail_seen_ = tail_.load(std::memory_order_acquire);
      if (head - tail_seen_ == capacity_) {
        dropped_.store(dropped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        return false;
      }
    }
    slots_[head % capacity_] = r;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer thread only. False when the ring is empty.
  bool try_pop(TraceRecord& out) noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_seen_) {
      head_seen_ = head_.load(std::memory_order_acquire);
      if (tail == head_seen_) return false;
    }
    out = slots_[tail % capacity_];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  std::size_t capacity() const noexcept { return capacity_; }
  // Any thread. Records pushed (accepted), popped, and dropped since construction.
  std::uint64_t pushed() const noexcept { return head_.load(std::memory_order_acquire); }
  std::uint64_t popped() const noexcept { return tail_.load(std::memory_order_acquire); }
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::size_t kLine = 64;  // bytes: keeps each side's counters apart

  std::size_t capacity_;
  std::unique_ptr<TraceRecord[]> slots_;
  alignas(kLine) std::atomic<std::uint64_t> head_{0};  // written by the producer
  std::uint64_t tail_seen_ = 0;                        // producer's last look at tail_
  std::atomic<std::uint64_t> dropped_{0};              // written by the producer
  alignas(kLine) std::atomic<std::uint64_t> tail_{0};  // written by the consumer
  std::uint64_t head_seen_ = 0;                        // consumer's last look at head_
};

}  // namespace smp
