#include "sweep_shard.h"

#include <fmt/format.h>

#include <charconv>
#include <stdexcept>
#include <string_view>
#include <tuple>

namespace smp::cli {
namespace {

using montecarlo::TrialShard;

std::optional<std::size_t> whole(std::string_view s) {
  std::size_t n = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), n);
  if (s.empty() || error != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return n;
}

// The variable's value as a whole number; a message naming it when it is unset or not one.
std::optional<std::size_t> whole_variable(const Environment& env, const char* name,
                                          const std::string& why, std::string& error) {
  const char* v = env(name);
  if (v == nullptr) {
    error = fmt::format("--shard {}: {} is not set ({})", why, name,
                        std::string(why) == "slurm" ? "not a task of a Slurm job array: submit "
                                                      "with sbatch --array=0-<N-1>"
                                                    : "not a pod of a Kubernetes Indexed Job");
    return std::nullopt;
  }
  const auto n = whole(v);
  if (!n) error = fmt::format("--shard {}: {}='{}' is not a whole number", why, name, v);
  return n;
}

ShardChoice slurm_shard(const Environment& env) {
  ShardChoice c;
  const auto id = whole_variable(env, "SLURM_ARRAY_TASK_ID", "slurm", c.error);
  if (!id) return c;
  const auto count = whole_variable(env, "SLURM_ARRAY_TASK_COUNT", "slurm", c.error);
  if (!count) return c;
  const auto min = whole_variable(env, "SLURM_ARRAY_TASK_MIN", "slurm", c.error);
  if (!min) return c;
  std::size_t step = 1;
  if (env("SLURM_ARRAY_TASK_STEP") != nullptr) {
    const auto s = whole_variable(env, "SLURM_ARRAY_TASK_STEP", "slurm", c.error);
    if (!s) return c;
    step = *s == 0 ? 1 : *s;
  }
  if (*count == 0 || *id < *min || (*id - *min) % step != 0 || (*id - *min) / step >= *count) {
    c.error = fmt::format(
        "--shard slurm: array task {} is not one of {} tasks from {} in steps of {}: give the "
        "array as one range, sbatch --array=0-<N-1>",
        *id, *count, *min, step);
    return c;
  }
  c.shard = TrialShard{(*id - *min) / step, *count};
  c.source = fmt::format("Slurm array task {} ({} of {})", *id, c.shard->index + 1, *count);
  return c;
}

ShardChoice k8s_shard(const Environment& env) {
  ShardChoice c;
  const auto index = whole_variable(env, "JOB_COMPLETION_INDEX", "k8s", c.error);
  if (!index) return c;
  const auto count = whole_variable(env, "SMP_SHARD_COUNT", "k8s", c.error);
  if (!count) return c;
  if (*index >= *count) {
    c.error = fmt::format(
        "--shard k8s: JOB_COMPLETION_INDEX={} is not below SMP_SHARD_COUNT={} "
        "(set it to the Job's completions)",
        *index, *count);
    return c;
  }
  c.shard = TrialShard{*index, *count};
  c.source = fmt::format("Kubernetes completion index {} ({} of {})", *index, *index + 1, *count);
  return c;
}

ShardChoice given_shard(const std::string& text) {
  ShardChoice c;
  const std::size_t slash = text.find('/');
  const auto k =
      slash == std::string::npos ? std::nullopt : whole(std::string_view(text).substr(0, slash));
  const auto n =
      slash == std::string::npos ? std::nullopt : whole(std::string_view(text).substr(slash + 1));
  if (!k || !n || *k < 1 || *k > *n) {
    c.error =
        fmt::format("--shard: '{}' is not K/N with 1 <= K <= N (e.g. 2/4), slurm or k8s", text);
    return c;
  }
  c.shard = TrialShard{*k - 1, *n};
  c.source = "--shard " + text;
  return c;
}

}  // namespace

std::string shard_name(const TrialShard& s) { return fmt::format("{}/{}", s.index + 1, s.count); }

std::string shard_trials_text(const TrialShard& s, std::size_t total) {
  const std::size_t n = s.trials(total);
  if (n == 0) return "none";
  if (n > 3) return fmt::format("{}, {}, ..., {}", s.trial(0), s.trial(1), s.trial(n - 1));
  std::string out;
  for (std::size_t k = 0; k < n; ++k) out += fmt::format("{}{}", k ? ", " : "", s.trial(k));
  return out;
}

ShardChoice choose_shard(const std::string& text, std::size_t total, const Environment& env) {
  ShardChoice c = text == "slurm" ? slurm_shard(env)
                  : text == "k8s" ? k8s_shard(env)
                                  : given_shard(text);
  if (c.shard && c.shard->trials(total) == 0) {
    c.error = fmt::format("{} holds no trial: the sweep has {} trial{}, at most {} shards",
                          c.source, total, total == 1 ? "" : "s", total);
    c.shard.reset();
  }
  return c;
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
    m.sweep_text = field(j, "sweep_text").get<std::string>();
    return m;
  } catch (const json::Json::exception& e) {  // a field of the wrong type
    throw std::runtime_error(fmt::format("{}: {}", name, e.what()));
  }
}

}  // namespace smp::cli
