#include "tune.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <thread>

#include "cli_support.h"
#include "smp/montecarlo/trial_runner.h"
#include "smp/montecarlo/tune_overrides.h"
#include "smp/montecarlo/tune_run.h"
#include "sweep.h"

namespace smp::cli {
namespace {

using montecarlo::CandidateScore;

// "1 h 02 min", "4 min 05 s", "12 s".
std::string duration_text(double s) {
  if (!std::isfinite(s)) return "?";
  const long t = std::lround(std::max(0.0, s));
  if (t >= 3600) return fmt::format("{} h {:02} min", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{} min {:02} s", t / 60, t % 60);
  return fmt::format("{} s", t);
}

std::string score_text(const CandidateScore& c, const montecarlo::TuneDefinition& t) {
  return fmt::format(
      "{}/{} succeeded, {} false goal{}, median {:.2f} s, p95 {:.2f} s, peak "
      "force {:.1f} N{}",
      c.successes, c.trials, c.false_goals, c.false_goals == 1 ? "" : "s", c.median_time,
      c.p95_time, c.peak_force,
      t.objective.peak_force_weight > 0.0 ? fmt::format(", objective {:.3f} s", c.objective) : "");
}

}  // namespace

CLI::App* add_tune(CLI::App& app, TuneArgs& a) {
  CLI::App* t = app.add_subcommand(
      "tune", "search a skill's parameters (CMA-ES) for the fastest skill that keeps its success");
  t->add_option("file", a.file, "tune file (tunes/*.yaml)")->required();
  t->add_option("-j,--jobs", a.jobs, "trials run at once (default: every core)")
      ->check(whole_number(1, kMaxJobs));
  t->add_option("--out", a.out,
                "output folder (default: the --resume folder, else runs/<tune>-<timestamp>)");
  t->add_option("--resume", a.resume,
                "a stopped tune's folder: the same search again, its evaluations read back from "
                "its tune.csv");
  t->add_option("--trials", a.trials, "training trials per evaluation, instead of the file's")
      ->check(whole_number(1, static_cast<long long>(montecarlo::kMaxTrials)));
  t->add_option("--evaluations", a.evaluations, "the budget's evaluations, instead of the file's")
      ->check(whole_number(1, montecarlo::kMaxTuneEvaluations));
  t->add_option("--held-out", a.held_out, "held-out trials, instead of the file's")
      ->check(whole_number(1, static_cast<long long>(montecarlo::kMaxTrials)));
  t->add_flag("!--no-figures", a.figures, "skip convergence.png");
  t->add_flag("--quiet", a.quiet, "no progress lines");
  return t;
}

int tune(const TuneArgs& a) {
  montecarlo::TuneLoad loaded = montecarlo::load_tune_file(a.file);
  if (print_diagnostics(loaded.diagnostics)) return kExitBadInput;
  montecarlo::TuneDefinition& t = *loaded.tune;
  montecarlo::TuneOverrides overrides;
  if (a.trials > 0) overrides.trials = a.trials;
  if (a.evaluations > 0) overrides.evaluations = a.evaluations;
  if (a.held_out > 0) overrides.held_out = a.held_out;
  if (const auto refused = montecarlo::apply_tune_overrides(t, overrides)) {
    print_error("tune", *refused);
    return kExitBadInput;
  }
  // The first training trial, with the skill's own values, is checked before anything is written.
  if (const auto error = montecarlo::first_training_trial_error(t)) {
    fmt::print(stderr, "{}\n", error->text());
    return kExitBadInput;
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = a.jobs > 0 ? a.jobs : cores;
  const std::string out = montecarlo::tune_out_folder(t, a.out, a.resume);
  const std::string resume_command = montecarlo::tune_resume_command(a.file, out, overrides);
  if (!a.quiet) {
    fmt::print(
        "tune {}: {} parameter{} of {}, {} training trials per evaluation (seeds {}..{}), "
        "population {}, budget {} evaluations{}, {} job{}, output in {}{}\n",
        t.name, t.search.size(), t.search.size() == 1 ? "" : "s", t.skill,
        t.training.total_trials(), t.training.seed, t.training.seed + t.training.total_trials() - 1,
        t.optimizer.population, t.budget.evaluations,
        std::isfinite(t.budget.wall_time) ? fmt::format(" or {}", duration_text(t.budget.wall_time))
                                          : "",
        jobs, jobs == 1 ? "" : "s", out,
        a.resume.empty() ? "" : fmt::format(" (resuming {})", a.resume));
    std::fflush(stdout);
  }
  for (const std::string& w : montecarlo::trial_count_warnings(t)) print_warning("tune", w);

  montecarlo::TuneRunOptions options;
  options.jobs = jobs;
  options.out = out;
  options.resume = a.resume;
  options.resume_command = resume_command;
  options.figures = a.figures;
  options.stop = StopSignals::flag();
  options.on_note = [&](const std::string& line) {
    if (a.quiet) return;
    fmt::print("{}\n", line);
    std::fflush(stdout);
  };
  options.on_generation = [&](const montecarlo::TuneProgress& p) {
    if (a.quiet) return;
    const double per_evaluation =
        p.evaluations > p.from_cache ? p.wall_s / double(p.evaluations - p.from_cache) : NAN;
    const double by_evaluations =
        per_evaluation * double(std::max<long>(0, t.budget.evaluations - long(p.evaluations)));
    // The wall budget's time left, and what the evaluations left would take at this pace.
    const std::string left =
        std::isfinite(t.budget.wall_time)
            ? fmt::format("{} of the {} wall budget left (the evaluations left: about {})",
                          duration_text(std::max(0.0, t.budget.wall_time - p.wall_s)),
                          duration_text(t.budget.wall_time), duration_text(by_evaluations))
            : fmt::format("the evaluations left: about {}", duration_text(by_evaluations));
    fmt::print("generation {}: {}/{} evaluations{}, best {}; {} used, {}\n",
               p.generation, p.evaluations, t.budget.evaluations,
               p.from_cache ? fmt::format(" ({} from --resume)", p.from_cache) : "",
               !p.best            ? "none"
               : p.best->feasible ? fmt::format("{} {:.3f} s ({})",
                                                montecarlo::time_statistic_name(t.objective.time),
                                                p.best->objective, score_text(*p.best, t))
                                  : fmt::format("infeasible ({})", score_text(*p.best, t)),
               duration_text(p.wall_s), left);
    std::fflush(stdout);
  };
  std::optional<StopSignals> signals(std::in_place);
  montecarlo::TuneOutcome r = montecarlo::run_tune(t, options);
  signals.reset();
  for (const std::string& w : r.warnings) print_warning("tune", w);
  if (!r.error.empty()) {
    print_error("tune", r.error);
    return kExitBadInput;
  }
  if (r.refused) {
    fmt::print(stderr, "{}\n", r.refused->text());
    return kExitBadInput;
  }
  if (r.stopped && !r.summary.best) {
    fmt::print("tune {}: stopped after {} evaluations; the checkpoint is in {}; to go on: {}\n",
               t.name, r.summary.evaluations, out, resume_command);
    return kExitInterrupted;
  }
  if (!r.summary.best) {
    print_error("tune", "no candidate was evaluated");
    return kExitFailure;
  }
  const montecarlo::EvaluationRecord& best = r.evaluations[*r.summary.best];
  const CandidateScore b = CandidateScore::from(best.result.measures, best.result.fitness);
  std::string values;
  for (std::size_t j = 0; j < t.search.size(); ++j)
    values +=
        fmt::format("{}{} = {}", j ? ", " : "", t.search[j].name, r.summary.best_values.texts[j]);
  fmt::print("tune {}: {} after {} evaluations in {} generations; best (generation {}, {}): {}\n",
             t.name, r.summary.end, r.summary.evaluations, r.summary.generations, best.generation,
             values, b.feasible ? "feasible" : "INFEASIBLE");
  fmt::print("  training: {}\n", score_text(b, t));
  if (r.summary.held_out) {
    const montecarlo::HeldOutCheck& h = *r.summary.held_out;
    fmt::print("  held-out: {} ({:.1f} %, 95 % interval {:.1f}-{:.1f} %)\n", score_text(h.score, t),
               100.0 * h.score.success_rate(), 100.0 * h.wilson.low, 100.0 * h.wilson.high);
  }
  fmt::print("  best.yaml, tune.csv, {}summary.json in {}\n", r.summary.held_out ? "held_out.csv, " : "", out);
  std::fflush(stdout);
  if (r.stopped) {
    fmt::print("tune {}: the held-out check was stopped; to run it again: {}\n", t.name,
               resume_command);
    return kExitInterrupted;
  }
  if (!b.feasible) {
    print_error("tune", fmt::format("infeasible: no candidate met the constraint (success >= "
                                    "{:g} with at most {} false goals) on the training trials; "
                                    "the best found is reported",
                                    t.constraint.success, t.constraint.false_goals));
    return kExitFailure;
  }
  if (r.summary.held_out && !r.held_out_feasible) {
    const montecarlo::HeldOutCheck& h = *r.summary.held_out;
    print_error("tune", fmt::format("the held-out check failed: {}/{} succeeded ({:.1f} %, 95 % "
                                    "interval {:.1f}-{:.1f} %) with {} false goals, against the "
                                    "constraint (success >= {:g} with at most {} false goals); "
                                    "best.yaml is the best found, not a skill that meets it",
                                    h.score.successes, h.score.trials,
                                    100.0 * h.score.success_rate(), 100.0 * h.wilson.low,
                                    100.0 * h.wilson.high, h.score.false_goals,
                                    t.constraint.success, t.constraint.false_goals));
    return kExitFailure;
  }
  return b.errors ? kExitFailure : kExitSuccess;
}

}  // namespace smp::cli
