#pragma once
// `smp sweep merge OUT SHARD_OUT... [--no-figures] [--quiet]` (docs/scale-out.md): combines the
// output folders of `smp sweep FILE --shard K/N` into OUT as the unsharded sweep writes it:
// results.csv byte for byte (the shards' rows in trial order), summary.json with its statistics
// recomputed from the merged rows (the same bytes but for the wall-clock fields: jobs is the
// shards' sum, wall_time_s the longest shard's and trials_per_minute from it), states.dot with
// the shards' transition counts added, and the figures. It refuses (exit 2, naming the shards) a
// folder that is not a shard's, shards of different builds, seeds, trial counts, sweep, skill or
// world files or splits, a shard given twice, a missing or an incomplete shard, and rows that are
// not their shard's. Exit 0 when every trial ran, 1 when one could not (as `smp sweep`).
// The merge is the library's (montecarlo/sweep_merge.h), and so is the writing of its outputs
// (montecarlo/sweep_outputs.h): this command reads its arguments, calls them and prints.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace smp::cli {

struct SweepMergeArgs {
  std::string out;                  // the merged output folder
  std::vector<std::string> shards;  // the shards' output folders, any order
  bool figures = true;
  bool quiet = false;
};

// Adds `merge` under the `sweep` subcommand.
CLI::App* add_sweep_merge(CLI::App& sweep, SweepMergeArgs& args);
int sweep_merge(const SweepMergeArgs& args);

}  // namespace smp::cli
