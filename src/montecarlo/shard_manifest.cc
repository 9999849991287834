#include "smp/montecarlo/shard_manifest.h"

#include <fmt/format.h>

#include <stdexcept>
#include <tuple>

#include "smp/montecarlo/build_id.h"
#include "smp/montecarlo/file_digest.h"

namespace smp::montecarlo {
namespace {

// The digest of the text the sweep read of `path` (what its trials ran), "" if it read none.
std::string kept_text_sha256(const files::FileSnapshot& snapshot, const std::string& path) {
  const std::string* text = snapshot.kept(path);
  return text ? sha256_hex(*text) : "";
}

}  // namespace

ShardManifest shard_manifest(const SweepDefinition& sweep, const files::FileSnapshot& snapshot,
                             const std::string& world_path, const TrialShard& shard,
                             const std::vector<TrialResult>& results, const SweepTiming& timing) {
  ShardManifest m;
  m.file = sweep.file;
  const std::string* sweep_text = snapshot.kept(sweep.file);
  m.sweep_text = sweep_text ? *sweep_text : "";
  m.file_sha256 = sha256_hex(m.sweep_text);
  m.skill = sweep.skill;
  m.skill_sha256 = kept_text_sha256(snapshot, sweep.skill);
  m.world = world_path;
  m.world_sha256 = kept_text_sha256(snapshot, world_path);
  m.seed = sweep.seed;
  m.trials = sweep.trials;
  m.grid_points = sweep.grid_points();
  m.total_trials = sweep.total_trials();
  m.build = build_id();
  m.shard = shard;
  m.trials_run = results.size();
  m.jobs = timing.jobs;
  m.wall_time_s = timing.wall_time_s;
  m.transitions = transition_counts(results);
  m.results_sha256 = sha256_hex(results_csv(sweep, results, world_path));
  return m;
}

json::Json manifest_json(const ShardManifest& m) {
  json::Json j;
  j["shard"] = {{"index", m.shard.index + 1},
                {"count", m.shard.count},
                {"holds", fmt::format("trials i with i % {} == {}", m.shard.count, m.shard.index)}};
  j["build"] = m.build;
  j["file"] = m.file;
  j["file_sha256"] = m.file_sha256;
  j["skill"] = m.skill;
  j["skill_sha256"] = m.skill_sha256;
  j["world"] = m.world;
  j["world_sha256"] = m.world_sha256;
  j["seed"] = m.seed;
  j["trials_per_grid_point"] = m.trials;
  j["grid_points"] = m.grid_points;
  j["total_trials"] = m.total_trials;
  j["trials_run"] = m.trials_run;
  j["jobs"] = m.jobs;
  j["wall_time_s"] = json::number(m.wall_time_s);
  json::Json& taken = j["transitions"] = json::Json::array();
  for (const auto& [key, count] : m.transitions.taken) {
    const auto& [from, to, event] = key;
    taken.push_back({{"from", from}, {"to", to}, {"event", event}, {"trials", count}});
  }
  j["results_sha256"] = m.results_sha256;
  j["sweep_text"] = m.sweep_text;
  return j;
}

ShardManifest manifest_of(const json::Json& j, const std::string& name) {
  const auto field = [&](const json::Json& o, const char* key) -> const json::Json& {
    if (!o.is_object() || !o.contains(key))
      throw std::runtime_error(fmt::format("{}: no \"{}\"", name, key));
    return o[key];
  };
  try {
    ShardManifest m;
    const json::Json& shard = field(j, "shard");
    const std::size_t k = field(shard, "index").get<std::size_t>();
    m.shard.count = field(shard, "count").get<std::size_t>();
    if (k < 1 || k > m.shard.count)
      throw std::runtime_error(
          fmt::format("{}: shard {}/{} is not K/N with 1 <= K <= N", name, k, m.shard.count));
    m.shard.index = k - 1;
    m.build = field(j, "build").get<std::string>();
    m.file = field(j, "file").get<std::string>();
    m.file_sha256 = field(j, "file_sha256").get<std::string>();
    m.skill = field(j, "skill").get<std::string>();
    m.skill_sha256 = field(j, "skill_sha256").get<std::string>();
    m.world = field(j, "world").get<std::string>();
    m.world_sha256 = field(j, "world_sha256").get<std::string>();
    m.seed = field(j, "seed").get<std::uint64_t>();
    m.trials = field(j, "trials_per_grid_point").get<int>();
    m.grid_points = field(j, "grid_points").get<std::size_t>();
    m.total_trials = field(j, "total_trials").get<std::size_t>();
    m.trials_run = field(j, "trials_run").get<std::size_t>();
    m.jobs = field(j, "jobs").get<int>();
    const json::Json& wall = field(j, "wall_time_s");
    m.wall_time_s = wall.is_null() ? 0.0 : wall.get<double>();
    for (const json::Json& t : field(j, "transitions")) {
      m.transitions.taken[{field(t, "from").get<std::string>(), field(t, "to").get<std::string>(),
                           field(t, "event").get<std::string>()}] =
          field(t, "trials").get<std::size_t>();
    }
    m.transitions.trials = m.trials_run;
    m.results_sha256 = field(j, "results_sha256").get<std::string>();
    m.sweep_text = field(j, "sweep_text").get<std::string>();
    return m;
  } catch (const json::Json::exception& e) {  // a field of the wrong type
    throw std::runtime_error(fmt::format("{}: {}", name, e.what()));
  }
}

}  // namespace smp::montecarlo
