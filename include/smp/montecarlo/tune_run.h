#pragma once
// A whole tune (docs/tuning.md): the CMA-ES search over the tune file's parameters, each
// candidate run on the training trials through run_trials (jobs threads; the same result for any
// jobs), tune.csv rewritten after each evaluation and checkpoint.json after each generation,
// then best.yaml, the best candidate's run on the held-out trials (its rows in held_out.csv, as
// a sweep's results.csv), summary.json and convergence.png. Resumed from a stopped run's
// folder, the same search is made again from its start with that run's evaluations answered
// from its tune.csv, so it ends where an uninterrupted run would have. Setup and reporting code.
#include <csignal>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "smp/montecarlo/cmaes_search.h"
#include "smp/montecarlo/tune_outputs.h"

namespace smp::montecarlo {

struct TuneProgress {
  int generation = 0;
  std::size_t evaluations = 0;         // made so far (from the cache too)
  std::size_t from_cache = 0;          // of them, answered by --resume's tune.csv
  std::optional<CandidateScore> best;  // the lowest fitness so far
  double wall_s = 0.0;                 // of this run
};

struct TuneRunOptions {
  int jobs = 1;                // trials at once
  std::string out;             // the output folder (created)
  std::string resume;          // a stopped run's folder (may be `out`): its tune.csv answers
  std::string resume_command;  // what checkpoint.json and a stop tell the user to run
  const volatile std::sig_atomic_t* stop = nullptr;  // nonzero: stop after the running trials
  bool figures = true;
  std::function<void(const TuneProgress&)> on_generation;
  std::function<void(const std::string&)> on_note;  // a line for the user (held-out start, ...)
};

struct TuneOutcome {
  std::vector<EvaluationRecord> evaluations;
  TuneSummary summary;
  bool stopped = false;               // Ctrl-C: no best.yaml nor held-out check
  bool feasible = false;              // the best candidate met the constraint on training
  // ... and on the held-out trials too (HeldOutCheck::score.feasible): a tune is feasible only
  // when both hold, so that a search that met the constraint by luck on its training trials
  // does not pass.
  bool held_out_feasible = false;
  std::optional<Diagnostic> refused;  // a trial did not load: the tune stopped
  std::string error;                  // the resume folder was refused, or an output failed
  std::vector<std::string> written;   // the files written
  std::vector<std::string> warnings;  // e.g. no figure (gnuplot missing)
};

// @throw files::WriteError when an output cannot be written.
TuneOutcome run_tune(const TuneDefinition& tune, const TuneRunOptions& options);

}  // namespace smp::montecarlo
