#include "smp/montecarlo/trial_shard.h"

#include <fmt/format.h>

namespace smp::montecarlo {

std::string shard_name(const TrialShard& shard) {
  return fmt::format("{}/{}", shard.index + 1, shard.count);
}

std::string shard_trials_text(const TrialShard& shard, std::size_t total) {
  const std::size_t n = shard.trials(total);
  if (n == 0) return "none";
  if (n > 3)
    return fmt::format("{}, {}, ..., {}", shard.trial(0), shard.trial(1), shard.trial(n - 1));
  std::string out;
  for (std::size_t k = 0; k < n; ++k) out += fmt::format("{}{}", k ? ", " : "", shard.trial(k));
  return out;
}

}  // namespace smp::montecarlo
