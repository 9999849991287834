#include "smp/montecarlo/shard_choice.h"

#include <fmt/format.h>

#include <charconv>
#include <string_view>

namespace smp::montecarlo {
namespace {

// The text as a whole number; nothing when it is not one (empty, a sign, trailing characters).
std::optional<std::size_t> whole_number_of(std::string_view text) {
  std::size_t n = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return n;
}

// The variable's value as a whole number; a message naming it when it is unset or not one.
std::optional<std::size_t> whole_variable(const Environment& env, const char* name,
                                          const std::string& scheduler, std::string& error) {
  const char* value = env(name);
  if (value == nullptr) {
    error = fmt::format("--shard {}: {} is not set ({})", scheduler, name,
                        scheduler == "slurm" ? "not a task of a Slurm job array: submit with "
                                               "sbatch --array=0-<N-1>"
                                             : "not a pod of a Kubernetes Indexed Job");
    return std::nullopt;
  }
  const auto n = whole_number_of(value);
  if (!n) error = fmt::format("--shard {}: {}='{}' is not a whole number", scheduler, name, value);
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
    const auto given = whole_variable(env, "SLURM_ARRAY_TASK_STEP", "slurm", c.error);
    if (!given) return c;
    step = *given == 0 ? 1 : *given;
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
  const auto k = slash == std::string::npos
                     ? std::nullopt
                     : whole_number_of(std::string_view(text).substr(0, slash));
  const auto n = slash == std::string::npos
                     ? std::nullopt
                     : whole_number_of(std::string_view(text).substr(slash + 1));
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

}  // namespace smp::montecarlo
