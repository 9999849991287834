#pragma once
// One shard of a sweep's trials (docs/scale-out.md): shard K of N holds the trials whose index i
// has i % N == K - 1, so every shard gets a share of every grid point and the shards' sizes
// differ by at most one. A shard's trials are independent of the others' (trial i's values and
// seed are a function of i alone, sampling.h), so the shards can run anywhere, in any order.
#include <cstddef>
#include <string>

namespace smp::montecarlo {

struct TrialShard {
  std::size_t index = 0;  // 0-based: shard K of N is index K - 1
  std::size_t count = 1;  // N, at least 1; 1: every trial

  bool holds(std::size_t trial) const noexcept { return trial % count == index; }
  // How many of `total` trials it holds.
  std::size_t trials(std::size_t total) const noexcept {
    return total > index ? (total - index + count - 1) / count : 0;
  }
  // Its k-th trial's index (k < trials(total)).
  std::size_t trial(std::size_t k) const noexcept { return index + k * count; }
};

// "K/N" (1-based K), for messages.
std::string shard_name(const TrialShard& shard);
// Its trials of `total`, for a message: "1, 5, 9" (three at most), "1, 5, ..., 97", "none".
std::string shard_trials_text(const TrialShard& shard, std::size_t total);

}  // namespace smp::montecarlo
