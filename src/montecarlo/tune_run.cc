#include "smp/montecarlo/tune_run.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "smp/config/yaml_text.h"
#include "smp/files/read_file.h"
#include "smp/files/write_file.h"
#include "smp/montecarlo/sweep_report.h"
#include "smp/montecarlo/trial_runner.h"
#include "smp/skill/loader.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxCheckpointBytes = 1 << 20;  // checkpoint.json: a few hundred bytes
constexpr std::uintmax_t kMaxTuneCsvBytes = 256 << 20;   // tune.csv: ~1 kB an evaluation

// A file of the folder through the one bounded reader (a device, a pipe or too large a file is
// refused before it is read whole); nothing and the reason in `error` when it cannot be read.
std::optional<std::string> read_resumed(const std::string& dir, const char* name,
                                        std::uintmax_t max_bytes, std::string_view what,
                                        std::string& error) {
  const fs::path path = fs::path(dir) / name;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    error = fmt::format("--resume {}: no checkpoint.json and tune.csv there", dir);
    return std::nullopt;
  }
  try {
    return files::read_regular_file(path.string(), max_bytes, what);
  } catch (const files::ReadError& e) {
    error = fmt::format("--resume {}: {}", dir, e.what());
    return std::nullopt;
  }
}

// A stopped run's evaluations, when its folder holds this search's checkpoint and tune.csv.
std::optional<EvaluationCache> resume_cache(const TuneDefinition& tune, const std::string& dir,
                                            std::string& error) {
  const auto checkpoint =
      read_resumed(dir, "checkpoint.json", kMaxCheckpointBytes, "a tune's checkpoint", error);
  if (!checkpoint) return std::nullopt;
  const auto csv = read_resumed(dir, "tune.csv", kMaxTuneCsvBytes, "a tune.csv", error);
  if (!csv) return std::nullopt;
  const auto signature = checkpoint_signature(*checkpoint);
  if (!signature || *signature != search_signature(tune)) {
    error = fmt::format(
        "--resume {}: its checkpoint is of another search (the tune file, the "
        "skill or the world changed; only budget: may)",
        dir);
    return std::nullopt;
  }
  const auto recorded = checkpoint_tune_csv(*checkpoint);
  if (!recorded || *recorded != tune_csv_fingerprint(*csv)) {
    error = fmt::format(
        "--resume {}: tune.csv is not the one its checkpoint.json was written with ({}): its "
        "evaluations would not be this search's",
        dir,
        recorded ? "edited, or copied from another tune"
                 : "the checkpoint records none: written by an older smp, run the tune again");
    return std::nullopt;
  }
  std::string why;
  auto cache = read_tune_csv(tune, *csv, &why);
  if (!cache) error = fmt::format("--resume {}: tune.csv: {}", dir, why);
  return cache;
}

// What every candidate of a tune shares: its skill and world files as first read, and the
// compiled models (a candidate's skill parameters change no model).
struct TuneReuse {
  files::FileSnapshot files;
  sim::ModelCache models;
};

// The candidate's trials, or nothing when Ctrl-C stopped them (or a trial did not load).
std::optional<std::vector<TrialResult>> run_candidate(const SweepDefinition& sweep,
                                                      const TuneRunOptions& o, TuneReuse& reuse,
                                                      std::optional<Diagnostic>& refused) {
  TrialRunOptions options;
  options.jobs = std::max(1, o.jobs);
  options.stop = o.stop;
  options.files = &reuse.files;
  options.models = &reuse.models;
  TrialRun run = run_trials(sweep, options);
  if (run.refused) {
    refused = std::move(run.refused);
    return std::nullopt;
  }
  if (run.results.size() < sweep.total_trials()) return std::nullopt;
  return std::move(run.results);
}

}  // namespace

TuneOutcome run_tune(const TuneDefinition& tune, const TuneRunOptions& o) {
  TuneOutcome outcome;
  const fs::path out(o.out);
  fs::create_directories(out);
  EvaluationCache cache;
  if (!o.resume.empty()) {
    auto loaded = resume_cache(tune, o.resume, outcome.error);
    if (!loaded) return outcome;
    cache = std::move(*loaded);
  }
  const std::string csv_path = (out / "tune.csv").string();
  const std::string checkpoint_path = (out / "checkpoint.json").string();
  // A run stopped before its first evaluation can be resumed too (a resumed one keeps the file
  // it reads until its own first evaluation rewrites it).
  if (o.resume.empty()) files::write_file_atomically(csv_path, tune_csv(tune, {}));

  SearchSettings settings;
  for (const SearchedParameter& p : tune.search) settings.start.push_back(p.to_unit(p.current));
  settings.population = tune.optimizer.population;
  settings.seed = static_cast<std::uint32_t>(tune.optimizer.seed);
  settings.step = tune.optimizer.step;
  settings.max_evaluations = tune.budget.evaluations;
  settings.max_wall_s = tune.budget.wall_time;

  TuneReuse reuse;
  std::vector<EvaluationRecord> records;  // as the search makes them, for tune.csv
  std::size_t from_cache = 0;
  std::optional<Diagnostic> refused;
  SearchCallbacks callbacks;
  callbacks.evaluate = [&](const std::vector<double>& x) {
    const SweepDefinition sweep = candidate_sweep(tune, tune.training, si_values(tune, x));
    const auto results = run_candidate(sweep, o, reuse, refused);
    if (!results) throw SearchStopped("stopped");
    const CandidateScore c = score(tune, *results, tune.training.max_time);
    return Evaluation{c.fitness, c.measures()};
  };
  // The checkpoint is written after every tune.csv, with its fingerprint, so that a resume finds
  // the two agreeing whenever the run stopped.
  CheckpointState checkpoint{0, 0, o.resume_command, ""};
  callbacks.on_evaluation = [&](const EvaluationRecord& r) {
    records.push_back(r);
    if (r.from_cache) ++from_cache;
    const std::string csv = tune_csv(tune, records);
    files::write_file_atomically(csv_path, csv);
    checkpoint.evaluations = records.size();
    checkpoint.tune_csv = tune_csv_fingerprint(csv);
    files::write_file_atomically(checkpoint_path, checkpoint_json(tune, checkpoint));
  };
  callbacks.on_generation = [&](const GenerationReport& g) {
    checkpoint.generation = g.generation;
    checkpoint.evaluations = g.evaluations;
    files::write_file_atomically(checkpoint_path, checkpoint_json(tune, checkpoint));
    if (!o.on_generation) return;
    TuneProgress p{g.generation, g.evaluations, from_cache, std::nullopt, g.wall_s};
    if (!records.empty()) {
      const EvaluationRecord& b = records.at(g.best);
      p.best = CandidateScore::from(b.result.measures, b.result.fitness);
    }
    o.on_generation(p);
  };
  callbacks.stop = [&] { return o.stop != nullptr && *o.stop != 0; };
  const auto started = std::chrono::steady_clock::now();
  SearchResult search = cmaes_search(settings, callbacks, cache);
  outcome.evaluations = search.evaluations;
  TuneSummary& s = outcome.summary;
  s.evaluations = search.evaluations.size();
  s.generations = search.generations;
  s.end = std::string(search_end_text(search.end));
  s.jobs = std::max(1, o.jobs);
  outcome.written = {csv_path, checkpoint_path};
  if (refused) {
    outcome.refused = std::move(refused);
    return outcome;
  }
  if (search.end == SearchEnd::kStopped) {
    outcome.stopped = true;
    // (A resumed run stopped before its first evaluation left the tune.csv it read, and its
    // checkpoint, as they were.)
    if (!records.empty() || o.resume.empty()) {
      checkpoint.generation = search.generations;
      checkpoint.evaluations = search.evaluations.size();
      checkpoint.tune_csv = tune_csv_fingerprint(tune_csv(tune, records));
      files::write_file_atomically(checkpoint_path, checkpoint_json(tune, checkpoint));
    }
    return outcome;
  }
  if (search.evaluations.empty()) return outcome;
  s.best = search.best;
  const EvaluationRecord& best = search.evaluations[search.best];
  const CandidateScore best_score = CandidateScore::from(best.result.measures, best.result.fitness);
  outcome.feasible = best_score.feasible;

  // best.yaml: the skill's own text as the candidates read it (their snapshot), the searched
  // values replaced; it must load.
  s.best_values = written_values(tune, si_values(tune, best.x));
  const std::string* kept = reuse.files.kept(tune.skill);
  Diagnostics unread;
  const auto skill_text =
      kept ? std::optional<std::string>(*kept) : config::read_config_file(tune.skill, unread);
  if (!skill_text) throw std::runtime_error(tune.skill + ": cannot read it again");
  const std::string best_text = best_skill_text(tune, *skill_text, s.best_values.texts);
  const std::string best_path = (out / "best.yaml").string();
  const skill::SkillLoad check = skill::load_skill_text(best_text, best_path);
  if (!check.skill) {
    outcome.error =
        fmt::format("best.yaml does not load: {}", check.diagnostics.all().empty()
                                                       ? std::string("?")
                                                       : check.diagnostics.all().front().text());
    return outcome;
  }
  files::write_file_atomically(best_path, best_text);
  outcome.written.push_back(best_path);

  // The held-out check: best.yaml's values (as written) on trials the search never saw.
  if (o.on_note)
    o.on_note(fmt::format("held-out check: the best candidate on {} trials, seeds {}..{}",
                          tune.held_out().total_trials(), tune.held_out_seed,
                          tune.held_out_seed + tune.held_out().total_trials() - 1));
  const SweepDefinition held = candidate_sweep(tune, tune.held_out(), s.best_values.si);
  const auto held_results = run_candidate(held, o, reuse, refused);
  if (refused) {
    outcome.refused = std::move(refused);
    return outcome;
  }
  if (held_results) {
    HeldOutCheck h;
    h.score = score(tune, *held_results, tune.training.max_time);
    h.wilson = wilson_interval(h.score.successes, h.score.trials);
    s.held_out = h;
    outcome.held_out_feasible = h.score.feasible;
    const std::string rows_path = (out / "held_out.csv").string();
    files::write_file_atomically(rows_path, results_csv(held, *held_results));
    outcome.written.push_back(rows_path);
  } else {
    outcome.stopped = true;  // Ctrl-C during the held-out trials: the search itself is done
  }
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::string summary_path = (out / "summary.json").string();
  files::write_file_atomically(summary_path, tune_summary_json(tune, search.evaluations, s));
  outcome.written.push_back(summary_path);
  if (o.figures) {
    try {
      outcome.written.push_back(write_convergence_plot(tune, search.evaluations, o.out));
    } catch (const std::exception& e) {  // gnuplot missing or failing: the rest is written
      outcome.warnings.push_back(fmt::format("no convergence.png: {}", e.what()));
    }
  }
  return outcome;
}

}  // namespace smp::montecarlo
