#pragma once
// What a tune writes (docs/tuning.md): tune.csv (every evaluation, and the cache --resume
// reads back), checkpoint.json, best.yaml (the skill file's own text with the searched values
// replaced in place, its comments kept), summary.json and convergence.png. Reporting only.
#include <optional>
#include <string>
#include <vector>

#include "smp/montecarlo/cmaes_search.h"
#include "smp/montecarlo/statistics.h"
#include "smp/montecarlo/tune_candidate.h"
#include "smp/montecarlo/tune_file.h"

namespace smp::montecarlo {

// One row per evaluation in search order: generation, index, the parameters in the tune file's
// units, trials, successes, false goals, errors, median and p95 time (s), peak force (N),
// objective (s), feasible, fitness, and the decision vector's exact key (hex floats).
std::string tune_csv(const TuneDefinition& tune, const std::vector<EvaluationRecord>& records);
// The evaluations of a tune.csv, by key; nothing (and *error says why) when it is not one of
// this tune's (another header) or a row does not read.
std::optional<EvaluationCache> read_tune_csv(const TuneDefinition& tune, const std::string& text,
                                             std::string* error);

// A text that names everything the evaluations depend on (the skill and world files' contents,
// the search, the training trials, the objective, the constraint and the optimizer; not the
// budget): a resumed run must have the stopped run's.
std::string search_signature(const TuneDefinition& tune);

struct CheckpointState {
  int generation = 0;
  std::size_t evaluations = 0;
  std::string resume_command;  // "smp tune FILE --resume DIR"
  // tune_csv_fingerprint() of the tune.csv written with it: a resume refuses another tune.csv
  // (one copied from another tune, a fitness edited).
  std::string tune_csv = "";
};
std::string checkpoint_json(const TuneDefinition& tune, const CheckpointState& state);
// The signature a checkpoint.json was written with; nothing if it has none.
std::optional<std::string> checkpoint_signature(const std::string& json_text);
// The tune.csv fingerprint a checkpoint.json was written with; nothing if it has none (an older
// smp's).
std::optional<std::string> checkpoint_tune_csv(const std::string& json_text);
// A fingerprint of a tune.csv's text (FNV-1a, 64 bits, as hex): what the checkpoint records of
// the evaluations so far. Not a security hash: it tells an edited or other file, not a forged one.
std::string tune_csv_fingerprint(const std::string& text);

// The searched values as best.yaml writes them: 4 significant digits in the tune file's unit
// ("12.35 mm/s"), and their SI numbers as the skill loader reads that text.
struct WrittenValues {
  std::vector<std::string> texts;
  std::vector<double> si;
};
WrittenValues written_values(const TuneDefinition& tune, const std::vector<double>& si);
// The skill file's text with each searched value's scalar replaced by `texts`, the rest (comments
// included) byte for byte. @throw std::runtime_error when the skill file changed since it loaded.
std::string best_skill_text(const TuneDefinition& tune, const std::string& skill_text,
                            const std::vector<std::string>& texts);

struct HeldOutCheck {
  CandidateScore score;
  Interval wilson;  // of the success rate, 95 %
};

struct TuneSummary {
  std::size_t evaluations = 0;
  int generations = 0;
  std::string end;                  // why the search ended
  std::optional<std::size_t> best;  // index into the records
  WrittenValues best_values;
  std::optional<HeldOutCheck> held_out;
  double wall_time_s = 0.0;
  int jobs = 1;
};
std::string tune_summary_json(const TuneDefinition& tune,
                              const std::vector<EvaluationRecord>& records, const TuneSummary& s);

// convergence.png (and .dat, .gp): the best fitness so far, the best feasible objective so far
// and each feasible candidate's objective against the evaluation.
// @throw GnuplotError, std::runtime_error.
std::string write_convergence_plot(const TuneDefinition& tune,
                                   const std::vector<EvaluationRecord>& records,
                                   const std::string& out_dir,
                                   const std::string& gnuplot = "gnuplot");

}  // namespace smp::montecarlo
