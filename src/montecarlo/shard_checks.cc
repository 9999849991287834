#include "smp/montecarlo/shard_checks.h"

#include <fmt/format.h>

#include <map>

namespace smp::montecarlo {

void check_same_run(const ShardOutput& a, const ShardOutput& b) {
  const ShardManifest &x = a.manifest, &y = b.manifest;
  const auto differ = [&](const char* what, const std::string& u, const std::string& v) {
    throw MergeRefused(fmt::format("shards of different {}: {} has {}, {} has {}", what, a.folder,
                                   u, b.folder, v));
  };
  if (x.build != y.build) differ("builds", "smp " + x.build, "smp " + y.build);
  if (x.seed != y.seed)
    differ("seeds", fmt::format("seed {}", x.seed), fmt::format("seed {}", y.seed));
  if (x.trials != y.trials)
    differ("trial counts", fmt::format("{} trials per grid point", x.trials),
           fmt::format("{} trials per grid point", y.trials));
  if (x.file_sha256 != y.file_sha256)
    differ("sweep files", fmt::format("{} (sha256 {})", x.file, x.file_sha256.substr(0, 12)),
           fmt::format("{} (sha256 {})", y.file, y.file_sha256.substr(0, 12)));
  if (x.skill_sha256 != y.skill_sha256)
    differ("skill files", fmt::format("{} (sha256 {})", x.skill, x.skill_sha256.substr(0, 12)),
           fmt::format("{} (sha256 {})", y.skill, y.skill_sha256.substr(0, 12)));
  if (x.world_sha256 != y.world_sha256)
    differ("world files", fmt::format("{} (sha256 {})", x.world, x.world_sha256.substr(0, 12)),
           fmt::format("{} (sha256 {})", y.world, y.world_sha256.substr(0, 12)));
  if (x.shard.count != y.shard.count)
    differ("splits (overlapping shards)", "shard " + shard_name(x.shard),
           "shard " + shard_name(y.shard));
}

void check_shards_cover(const std::vector<ShardOutput>& shards) {
  const std::size_t n = shards.front().manifest.shard.count;
  const std::size_t total = shards.front().manifest.total_trials;
  std::map<std::size_t, const ShardOutput*> by_index;
  for (const ShardOutput& s : shards) {
    const auto [at, fresh] = by_index.emplace(s.manifest.shard.index, &s);
    if (!fresh)
      throw MergeRefused(fmt::format("shard {} given twice (overlapping shards): {} and {}",
                                     shard_name(s.manifest.shard), at->second->folder, s.folder));
  }
  std::string missing;
  std::size_t missed = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (by_index.count(k)) continue;
    const TrialShard shard{k, n};
    missing += fmt::format("{}{} (trials {})", missed++ ? ", " : "", shard_name(shard),
                           shard_trials_text(shard, total));
  }
  if (missed)
    throw MergeRefused(fmt::format("missing shard{} {}: give every shard's output folder",
                                   missed == 1 ? "" : "s", missing));
  for (const ShardOutput& s : shards) {
    const std::size_t share = s.manifest.shard.trials(total);
    if (s.manifest.trials_run != share)
      throw MergeRefused(
          fmt::format("{}: shard {} ran {} of its {} trials (interrupted): run it again", s.folder,
                      shard_name(s.manifest.shard), s.manifest.trials_run, share));
  }
}

}  // namespace smp::montecarlo
