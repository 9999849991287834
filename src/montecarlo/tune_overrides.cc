#include "smp/montecarlo/tune_overrides.h"

#include <fmt/format.h>

#include <vector>

#include "smp/montecarlo/out_folder.h"
#include "smp/montecarlo/sampling.h"
#include "smp/montecarlo/trial_runner.h"
#include "smp/montecarlo/tune_candidate.h"

namespace smp::montecarlo {
namespace {

// "--trials: 0 is not a whole number from 1 to 10000000" when `v` is given and out of range.
std::optional<std::string> out_of_range(const char* option, const std::optional<long long>& v,
                                        long long high) {
  if (!v || (*v >= 1 && *v <= high)) return std::nullopt;
  return fmt::format("{}: {} is not a whole number from 1 to {}", option, *v, high);
}

}  // namespace

std::optional<std::string> apply_tune_overrides(TuneDefinition& t, const TuneOverrides& o) {
  const long long max_trials = static_cast<long long>(kMaxTrials);
  if (auto e = out_of_range("--trials", o.trials, max_trials)) return e;
  if (auto e = out_of_range("--evaluations", o.evaluations, kMaxTuneEvaluations)) return e;
  if (auto e = out_of_range("--held-out", o.held_out, max_trials)) return e;
  if (o.trials) t.training.trials = static_cast<int>(*o.trials);
  if (o.evaluations) t.budget.evaluations = static_cast<int>(*o.evaluations);
  if (o.held_out) t.held_out_trials = static_cast<int>(*o.held_out);
  if (t.budget.evaluations < t.optimizer.population + 1)
    return fmt::format(
        "--evaluations {} is fewer than the start and one generation of the population's {} (at "
        "least {})",
        t.budget.evaluations, t.optimizer.population, t.optimizer.population + 1);
  const SeedRange training{t.training.seed, t.training.total_trials()};
  const SeedRange held{t.held_out_seed, t.held_out().total_trials()};
  if (!(o.trials || o.held_out)) return std::nullopt;  // (the file's own were checked)
  for (const auto& [range, what] : {std::pair{training, "training"}, std::pair{held, "held-out"}})
    if (range.wraps())
      return fmt::format(
          "--trials or --held-out make {} {} trials from seed {}, past the last "
          "seed 2^64 - 1 (they would wrap onto seeds 0, 1, ...)",
          range.count, what, range.first);
  if (overlap(training, held))
    return fmt::format(
        "--trials or --held-out make the training seeds {} overlap the held-out seeds {}",
        training.text(), held.text());
  return std::nullopt;
}

std::optional<Diagnostic> first_training_trial_error(const TuneDefinition& t) {
  std::vector<double> own;
  for (const SearchedParameter& p : t.search) own.push_back(p.current);
  return load_trial(candidate_sweep(t, t.training, own), 0).error;
}

std::string tune_resume_command(const std::string& file, const std::string& out,
                                const TuneOverrides& o) {
  std::string command = fmt::format("smp tune {} --resume {}", file, out);
  if (o.trials) command += fmt::format(" --trials {}", *o.trials);
  if (o.evaluations) command += fmt::format(" --evaluations {}", *o.evaluations);
  if (o.held_out) command += fmt::format(" --held-out {}", *o.held_out);
  return command;
}

std::string tune_out_folder(const TuneDefinition& t, const std::string& out,
                            const std::string& resume) {
  if (!out.empty()) return out;
  return !resume.empty() ? resume : default_out_folder(t.name);
}

}  // namespace smp::montecarlo
