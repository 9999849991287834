#pragma once
// `smp sweep merge OUT SHARD_OUT...` (docs/scale-out.md): the output folders of `smp sweep FILE
// --shard K/N` combined into what the unsharded sweep writes (sweep_outputs.h writes it):
// results.csv byte for byte (the shards' rows in trial order), the trials' results for
// summary.json's statistics and the figures, the shards' transition counts added for states.dot,
// and the timing (jobs: the shards' sum, wall time: the longest shard's). Reporting code.
#include <cstddef>
#include <string>
#include <vector>

#include "smp/montecarlo/sweep_file.h"
#include "smp/montecarlo/sweep_outputs.h"
#include "smp/montecarlo/sweep_report.h"
#include "smp/report/skill_graph.h"

namespace smp::montecarlo {

// The shards combined.
struct MergedSweep {
  SweepDefinition sweep;             // as the shards ran it (from the text they recorded)
  std::vector<TrialResult> results;  // every trial's, trial order, read back from the rows
  std::string results_csv;           // the shards' rows in trial order: the whole run's bytes
  SweepTiming timing;                // the shards' threads summed, the longest shard's time
  report::TransitionCounts transitions;  // the shards' counts added, over every trial
  std::string world_path;            // the world file the shards read (shard.json's "world")
  std::size_t shards = 0;            // how many were merged
};

// Reads and checks the shards' folders (any order; shard_output.h, shard_checks.h), then
// combines them. `out` is where the merge will write: a shard's own folder is refused. Nothing is
// written. @throw MergeRefused naming the shards (a folder that is not a shard's, shards of
// different builds, seeds, trial counts, sweep, skill or world files or splits, a shard given
// twice, a missing or an incomplete shard, rows that are not their shard's, out a shard's folder);
// std::runtime_error for a shard.json or results.csv that does not read.
MergedSweep merge_shards(const std::vector<std::string>& folders, const std::string& out);

// What write_sweep_outputs writes the merge with: its rows, counts, timing and world, and
// `skill` (trial 0's machine, for states.dot; null: no states.dot).
SweepOutputOptions merged_outputs(const MergedSweep& merged, const skill::SkillDefinition* skill);

}  // namespace smp::montecarlo
