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

// One control cycle as the trace records it: fixed-size, no pointers, no strings.
struct TraceRecord {
  static constexpr std::size_t kMaxColumns = 32;  // sensing outputs + caller's (truth) columns

  std::uint64_t seq = 0;           // 0, 1, 2, ... one per record, dropped ones included
  double t = 0.0;                  // s, skill time
  std::uint32_t state = 0;         // the skill state's index (SkillDefinition::states)
  std::uint32_t columns = 0;       // how many of `extra` are used
  double v_cmd[6] = {};            // m/s, rad/s, tool frame: the skill's commanded twist
  double v_ref[6] = {};            // m/s, rad/s, tool frame: after accommodation
  double wrench[6] = {};           // N, N m, tool frame: the conditioned wrench
  double position[3] = {};         // m, task frame: the tool's position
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
