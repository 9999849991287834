#pragma once
// `smp sweep FILE --shard K/N|slurm|k8s` (docs/scale-out.md): which shard of the trials this
// process runs (montecarlo/trial_shard.h: trial i is shard (i % N) + 1's), and shard.json, what
// the shard writes beside its results.csv and summary.json for `smp sweep merge` to check.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "smp/montecarlo/sweep_file.h"
#include "smp/montecarlo/trial_shard.h"
#include "smp/report/skill_graph.h"
#include "smp/trace/json.h"

namespace smp::cli {

// The environment, as std::getenv reads it (a test may pass its own).
using Environment = std::function<const char*(const char*)>;

struct ShardChoice {
  std::optional<montecarlo::TrialShard> shard;  // set when it was understood
  std::string error;                            // else why not (a whole message)
  std::string source;                           // "--shard 2/4", "Slurm array task 3 of 4"
};
// "K/N" (1 <= K <= N), "slurm" (SLURM_ARRAY_TASK_ID, _MIN, _STEP and _COUNT of a job array:
// `--array=0-3` or `--array=1-4`, the task's place in the array is its shard), "k8s" (a
// Kubernetes Indexed Job's JOB_COMPLETION_INDEX, 0-based, and SMP_SHARD_COUNT, set to the Job's
// completions). A shard that would hold none of `total` trials is refused too.
ShardChoice choose_shard(const std::string& text, std::size_t total, const Environment& env);

// What a shard ran, for `smp sweep merge`: everything that must be the same across the shards
// of one sweep, and the shard's own place, counts and timing.
struct ShardManifest {
  std::string file;                 // the sweep file, as named (summary.json's "file")
  std::string file_sha256;          // of its bytes, which sweep_text holds
  std::string sweep_text;           // the sweep file's text: the merge loads the sweep from it
  std::string skill, skill_sha256;  // the skill file (the sweep's path) and its bytes' digest
  std::string world, world_sha256;  // the world file read (trial 0's) and its digest
  std::uint64_t seed = 0;           // the sweep's base seed
  int trials = 0;                   // per grid point (after --trials)
  std::size_t grid_points = 1, total_trials = 0;
  std::string build;             // cli::build_id() of the smp that ran it
  montecarlo::TrialShard shard;  // which shard
  std::size_t trials_run = 0;    // the shard's trials that ran (all of them: complete)
  int jobs = 1;                  // threads
  double wall_time_s = 0.0;      // s, its sweep's wall time
  TransitionCounts transitions;  // over its trials (states.dot's counts)
};

json::Json manifest_json(const ShardManifest& m);
// @throw std::runtime_error naming what is missing or of the wrong type (prefixed by `name`).
ShardManifest manifest_of(const json::Json& j, const std::string& name);

// "K/N" of a shard (1-based K).
std::string shard_name(const montecarlo::TrialShard& s);
// Its trials of `total`, for a message: "1, 5, 9" (three at most), "1, 5, ..., 97".
std::string shard_trials_text(const montecarlo::TrialShard& s, std::size_t total);

}  // namespace smp::cli
