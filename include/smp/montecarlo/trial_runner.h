#pragma once
// A sweep's trials in the simulated cell on several threads: what `smp sweep` runs, and what a
// tuner or the Python bindings call. Each worker samples and loads the next trial's skill and
// world when it reaches it (sweep/sampling.h: the values are a function of the trial's index),
// runs it through sim::CellRun and drops it, so memory grows with the jobs and the results, not
// with the trials, and the first trial starts at once. The results are the same whatever the
// jobs. Setup and reporting code: strings, allocation and threads are fine here.
#include <csignal>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "smp/montecarlo/sweep_report.h"
#include "smp/montecarlo/trial_shard.h"
#include "smp/sim/world_config.h"
#include "smp/skill/definition.h"

namespace smp::montecarlo {

// One trial ready to run: its values, and the skill and world loaded with them (the world's
// seed the trial's).
struct LoadedTrial {
  TrialValues values;
  SkillDefinition skill;
  sim::WorldConfig world;
  std::string world_path;  // the world file read: the sweep's, else the skill's default world
};

struct TrialLoad {
  std::optional<LoadedTrial> trial;  // set when it loaded
  // Else its first error, "trial K (seed S): ...", at the swept parameter's key in the sweep
  // file when the loaders refused a drawn value (the message then names the --set it made).
  std::optional<Diagnostic> error;
  std::vector<Diagnostic> warnings;  // the loaders' warnings about this trial's files and values
};
TrialLoad load_trial(const SweepDefinition& sweep, std::size_t index);

struct TrialRunOptions {
  int jobs = 1;  // trials run at once, each on its own thread (at least 1)
  // Nonzero (may be null; e.g. set by a signal handler): no further trial starts, those running
  // finish.
  const volatile std::sig_atomic_t* stop = nullptr;
  // Called as each trial ends, one call at a time, on the worker's thread (may be empty).
  std::function<void(const TrialResult&)> on_done;
  // Only this shard's trials (trial_shard.h); the default: every trial.
  TrialShard shard;
};

struct TrialRun {
  std::vector<TrialResult> results;   // the trials that ran, in trial order
  std::optional<Diagnostic> refused;  // the first trial that did not load: the sweep stopped
  std::size_t refused_trial = 0;      // its index, when refused
};

// Runs sweep.total_trials() trials (only the shard's, with options.shard) of sweep.max_time (s,
// simulated) each. A trial that loads but cannot run (what CellRun throws) is a result with its
// error; one that does not load stops the sweep (TrialRun::refused). Trials already running
// finish in either case.
TrialRun run_trials(const SweepDefinition& sweep, const TrialRunOptions& options);

}  // namespace smp::montecarlo
