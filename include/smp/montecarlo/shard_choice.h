#pragma once
// `--shard K/N|slurm|k8s` (docs/scale-out.md): which shard of a sweep's trials this process runs
// (trial_shard.h), as given or from the environment of the scheduler that started it. Setup code.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "smp/montecarlo/trial_shard.h"

namespace smp::montecarlo {

// The environment, as std::getenv reads it (a test may pass its own).
using Environment = std::function<const char*(const char*)>;

struct ShardChoice {
  std::optional<TrialShard> shard;  // set when it was understood
  std::string error;                // else why not (a whole message)
  std::string source;               // "--shard 2/4", "Slurm array task 3 (4 of 4)"
};
// "K/N" (1 <= K <= N), "slurm" (SLURM_ARRAY_TASK_ID, _MIN, _STEP and _COUNT of a job array:
// `--array=0-3` or `--array=1-4`, the task's place in the array is its shard), "k8s" (a
// Kubernetes Indexed Job's JOB_COMPLETION_INDEX, 0-based, and SMP_SHARD_COUNT, set to the Job's
// completions). A shard that would hold none of `total` trials is refused too.
ShardChoice choose_shard(const std::string& text, std::size_t total, const Environment& env);

}  // namespace smp::montecarlo
