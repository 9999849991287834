#include "smp/trace/record_ring.h"

#include <gtest/gtest.h>

#include <thread>

namespace smp {
namespace {

TraceRecord numbered(std::uint64_t seq) {
  TraceRecord r;
  r.seq = seq;
  r.t = 1e-3 * static_cast<double>(seq);
  r.extra[TraceRecord::kMaxColumns - 1] = static_cast<double>(seq);  // the last byte travels too
  return r;
}

TEST(RecordRing, KeepsOrderAndCountsExactlyTheRecordsAFullRingDrops) {
  constexpr std::size_t kCapacity = 100, kOver = 37;
  RecordRing ring(kCapacity);
  std::size_t accepted = 0;
  for (std::uint64_t i = 0; i < kCapacity + kOver; ++i) accepted += ring.try_push(numbered(i));
  EXPECT_EQ(accepted, kCapacity);
  EXPECT_EQ(ring.dropped(), kOver);
  EXPECT_EQ(ring.pushed(), kCapacity);
  TraceRecord r;
  for (std::uint64_t i = 0; i < kCapacity; ++i) {
    ASSERT_TRUE(ring.try_pop(r));
    EXPECT_EQ(r.seq, i);  // the first ones kept, the later ones dropped
    EXPECT_EQ(r.extra[TraceRecord::kMaxColumns - 1], static_cast<double>(i));
  }
  EXPECT_FALSE(ring.try_pop(r));
  // Room again: pushes succeed after the wrap, dropped stays where it was.
  for (std::uint64_t i = 0; i < kCapacity; ++i) EXPECT_TRUE(ring.try_push(numbered(1000 + i)));
  EXPECT_FALSE(ring.try_push(numbered(0)));
  EXPECT_EQ(ring.dropped(), kOver + 1);
  ASSERT_TRUE(ring.try_pop(r));
  EXPECT_EQ(r.seq, 1000u);
}

TEST(RecordRing, RefusesNoCapacity) { EXPECT_THROW(RecordRing(0), std::invalid_argument); }

// A producer and a consumer thread through a ring of 1024: what arrives arrives once and in
// order (seq strictly increasing, every byte of the record intact), and what did not arrive was
// counted as dropped. `retry`: the producer pushes again until the ring takes the record, so
// every seq must arrive, one after the other.
void run_threads(bool retry, std::uint64_t n, std::uint64_t& received, std::uint64_t& dropped,
                 bool& in_order) {
  RecordRing ring(1024);
  std::atomic<bool> done{false};
  received = 0;
  in_order = true;
  std::thread consumer([&] {
    TraceRecord r;
    std::uint64_t last = 0;
    bool first = true;
    for (;;) {
      const bool finished = done.load(std::memory_order_acquire);
      bool any = false;
      while (ring.try_pop(r)) {
        if (!first && (retry ? r.seq != last + 1 : r.seq <= last)) in_order = false;
        if (r.extra[TraceRecord::kMaxColumns - 1] != static_cast<double>(r.seq)) in_order = false;
        last = r.seq;
        first = false;
        ++received;
        any = true;
      }
      if (finished && !any) break;
      if (!any) std::this_thread::yield();
    }
  });
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < n; ++i) {
      while (!ring.try_push(numbered(i)) && retry) std::this_thread::yield();
    }
    done.store(true, std::memory_order_release);
  });
  producer.join();
  consumer.join();
  dropped = ring.dropped();
}

TEST(RecordRing, AMillionRecordsAcrossThreadsArriveOnceInOrderOrAreCounted) {
  constexpr std::uint64_t kN = 1'000'000;
  std::uint64_t received = 0, dropped = 0;
  bool in_order = false;
  run_threads(true, kN, received, dropped, in_order);  // every record delivered
  EXPECT_TRUE(in_order);
  EXPECT_EQ(received, kN);

  run_threads(false, kN, received, dropped, in_order);  // the recorder's way: never waits
  EXPECT_TRUE(in_order);
  EXPECT_EQ(received + dropped, kN);
  RecordProperty("dropped_without_retry", static_cast<int>(dropped));
}

}  // namespace
}  // namespace smp
