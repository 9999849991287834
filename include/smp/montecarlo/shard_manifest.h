#pragma once
// shard.json (docs/scale-out.md): what a shard of a sweep (`smp sweep FILE --shard K/N`) writes
// beside its results.csv and summary.json for `smp sweep merge` to check: what must be the same
// across the shards of one sweep, and the shard's own place, counts and timing. Reporting code.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "smp/files/file_snapshot.h"
#include "smp/montecarlo/sweep_file.h"
#include "smp/montecarlo/sweep_report.h"
#include "smp/montecarlo/trial_shard.h"
#include "smp/report/skill_graph.h"
#include "smp/trace/json.h"

namespace smp::montecarlo {

// What a shard ran.
struct ShardManifest {
  std::string file;                 // the sweep file, as named (summary.json's "file")
  std::string file_sha256;          // of its bytes, which sweep_text holds
  std::string sweep_text;           // the sweep file's text: the merge loads the sweep from it
  std::string skill, skill_sha256;  // the skill file (the sweep's path) and its bytes' digest
  std::string world, world_sha256;  // the world file read (trial 0's) and its digest
  std::uint64_t seed = 0;           // the sweep's base seed
  int trials = 0;                   // per grid point (after --trials)
  std::size_t grid_points = 1, total_trials = 0;
  std::string build;             // build_id() of the smp that ran it (build_id.h)
  TrialShard shard;              // which shard
  std::size_t trials_run = 0;    // the shard's trials that ran (all of them: complete)
  int jobs = 1;                  // threads
  double wall_time_s = 0.0;      // s, its sweep's wall time
  report::TransitionCounts transitions;  // over its trials (states.dot's counts)
  // Of the results.csv written beside it: the merge refuses rows edited since (a result or a
  // peak force changed by hand reads back as well as the original).
  std::string results_sha256;
};

// The manifest of a shard's run: the sweep, skill and world files as the sweep read them when it
// started (`snapshot`'s texts, not the files as they may be now; a file it never read has the
// digest ""), the running build, the results' count and transitions, and the digest of their
// results.csv (as results_csv writes it with `world_path`).
ShardManifest shard_manifest(const SweepDefinition& sweep, const files::FileSnapshot& snapshot,
                             const std::string& world_path, const TrialShard& shard,
                             const std::vector<TrialResult>& results, const SweepTiming& timing);

json::Json manifest_json(const ShardManifest& manifest);
// The manifest that manifest_json wrote. `name` stands for the file in messages.
// @throw std::runtime_error "NAME: no \"FIELD\"", "NAME: shard 0/3 is not K/N ...", or naming
// a field of the wrong type.
ShardManifest manifest_of(const json::Json& j, const std::string& name);

}  // namespace smp::montecarlo
