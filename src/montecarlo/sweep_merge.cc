#include "smp/montecarlo/sweep_merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <utility>

#include "smp/montecarlo/results_rows.h"
#include "smp/montecarlo/shard_checks.h"
#include "smp/montecarlo/shard_output.h"

namespace smp::montecarlo {

MergedSweep merge_shards(const std::vector<std::string>& folders, const std::string& out) {
  namespace fs = std::filesystem;
  std::vector<ShardOutput> shards;
  for (const std::string& folder : folders) shards.push_back(read_shard_output(folder));
  if (shards.empty()) throw MergeRefused("no shard to merge: give every shard's output folder");
  std::error_code ec;
  for (const ShardOutput& s : shards)
    if (fs::exists(out) && fs::equivalent(out, s.folder, ec))
      throw MergeRefused(
          fmt::format("{} is the shard {}'s folder: merge into another", out, s.folder));
  // Another command's outputs would be overwritten (a tune's summary.json, a run's): refused.
  for (const auto& [file, whose] :
       {std::pair{"tune.csv", "a tune's (smp tune)"}, std::pair{"checkpoint.json", "a tune's"},
        std::pair{"trace.csv", "a run's (smp run)"}, std::pair{"shard.json", "a shard's"}}) {
    if (fs::exists(fs::path(out) / file, ec))
      throw MergeRefused(
          fmt::format("{} holds {}, {} output: merge into a folder of its own", out, file, whose));
  }
  for (const ShardOutput& s : shards) check_same_run(shards.front(), s);
  check_shards_cover(shards);

  MergedSweep merged;
  merged.sweep = sweep_of_shard(shards.front());
  merged.world_path = shards.front().manifest.world;
  merged.shards = shards.size();
  std::vector<ShardRows> rows;
  for (const ShardOutput& shard : shards) rows.push_back(read_shard_rows(merged.sweep, shard));

  // The rows by trial: shard K's k-th row is trial K - 1 + k N.
  const std::size_t total = merged.sweep.total_trials();
  merged.results.resize(total);
  std::vector<const std::vector<std::string>*> cells(total);
  merged.timing = {0.0, 0};
  for (std::size_t k = 0; k < shards.size(); ++k) {
    for (std::size_t i = 0; i < rows[k].results.size(); ++i) {
      const std::size_t trial = rows[k].results[i].values.index;
      merged.results[trial] = std::move(rows[k].results[i]);
      cells[trial] = &rows[k].table.rows[i];
    }
    const ShardManifest& m = shards[k].manifest;
    merged.timing.jobs +=
        m.jobs;  // the shards ran at once: their threads added, the longest's time
    merged.timing.wall_time_s = std::max(merged.timing.wall_time_s, m.wall_time_s);
    for (const auto& [key, n] : m.transitions.taken) merged.transitions.taken[key] += n;
  }
  merged.transitions.trials = total;
  merged.results_csv = csv_line(rows.front().table.columns);
  for (const auto* row : cells) merged.results_csv += csv_line(*row);
  return merged;
}

SweepOutputOptions merged_outputs(const MergedSweep& merged, const skill::SkillDefinition* skill) {
  SweepOutputOptions o;
  o.timing = merged.timing;
  o.world_path = merged.world_path;
  o.skill = skill;
  o.transitions = merged.transitions;
  o.results_csv = merged.results_csv;
  return o;
}

}  // namespace smp::montecarlo
