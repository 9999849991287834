#pragma once
// What `smp sweep merge` asks of the shards together (docs/scale-out.md): that they ran the same
// sweep with the same smp, and that they are every shard of one split, each once and complete.
// Reporting code.
#include <vector>

#include "smp/montecarlo/shard_output.h"

namespace smp::montecarlo {

// `b` ran what `a` ran: the same build, seed, trials per grid point, sweep, skill and world files
// (by digest) and the same split. @throw MergeRefused naming the first that differs, "shards of
// different seeds: A has seed 500, B has seed 900".
void check_same_run(const ShardOutput& a, const ShardOutput& b);

// Each of the first shard's split's N shards is there exactly once and ran all its trials
// (shards not empty, of one split: check_same_run). @throw MergeRefused "shard 1/3 given twice
// (overlapping shards): A and C", "missing shard 2/3 (trials 1, 4): ...", "C: shard 3/3 ran 1 of
// its 2 trials (interrupted): run it again".
void check_shards_cover(const std::vector<ShardOutput>& shards);

}  // namespace smp::montecarlo
