#pragma once
// A sweep's trials in the simulated cell on several threads: what `smp sweep` runs, and what a
// tuner or the Python bindings call. The skill and world files are read once (a snapshot of
// their texts); each worker samples and loads the next trial's skill and world from those texts
// when it reaches it (sweep/sampling.h: the values are a function of the trial's index), runs it
// through sim::CellRun on a model from the run's cache (compiled once per geometry, the start
// pose written in: sim/model_cache.h) and drops it, so memory grows with the jobs and the
// results, not with the trials, and the first trial starts at once. The results are the same
// whatever the jobs. Setup and reporting code: strings, allocation and threads are fine here.
#include <csignal>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "smp/files/file_snapshot.h"
#include "smp/montecarlo/sweep_report.h"
#include "smp/montecarlo/trial_shard.h"
#include "smp/sim/model_cache.h"
#include "smp/sim/world_config.h"
#include "smp/skill/definition.h"

namespace smp::montecarlo {

// One trial ready to run: its values, and the skill and world loaded with them (the world's
// seed the trial's).
struct LoadedTrial {
  TrialValues values;
  skill::SkillDefinition skill;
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
// The skill and world texts from `files` when given (a sweep's snapshot: every trial loads the
// texts its first trial read), else read from disk.
TrialLoad load_trial(const SweepDefinition& sweep, std::size_t index,
                     files::FileSnapshot* files = nullptr);

struct TrialRunOptions {
  int jobs = 1;  // trials run at once, each on its own thread (at least 1)
  // Nonzero (may be null; e.g. set by a signal handler): no further trial starts, those running
  // finish.
  const volatile std::sig_atomic_t* stop = nullptr;
  // Called as each trial ends, one call at a time, on the worker's thread (may be empty).
  std::function<void(const TrialResult&)> on_done;
  // Only this shard's trials (trial_shard.h); the default: every trial.
  TrialShard shard;
  // The sweep's files as read once (may be null: the run reads them once into its own). Give
  // the snapshot that loaded trial 0 to record the digests of what the trials ran.
  files::FileSnapshot* files = nullptr;
  // Compiled models shared by the trials (may be null: the run keeps its own; model_cache.h).
  sim::ModelCache* models = nullptr;
  // false: each trial reads its files from disk and compiles its model, as before the snapshot
  // and the cache (the same results, bit for bit: for the tests and benchmarks that show it).
  bool reuse = true;
  // Time each trial's load and run, and the physics' share (TrialRun's seconds; benchmarks).
  bool profile = false;
  // Runs one loaded trial on worker `slot` (0 to jobs - 1: each worker's own, for the whole
  // sweep) and returns its summary with the ground truth, or throws (the trial's error). Empty:
  // in the simulated cell in lockstep (sim::CellRun on the run's models, for sweep.max_time s).
  // Else, e.g. over UR's protocols against an emulated controller (ursweep/).
  std::function<RunSummary(LoadedTrial& trial, int slot)> run;
};

struct TrialRun {
  std::vector<TrialResult> results;   // the trials that ran, in trial order
  std::optional<Diagnostic> refused;  // the first trial that did not load: the sweep stopped
  std::size_t refused_trial = 0;      // its index, when refused
  // With TrialRunOptions::profile, summed over the trials (s of wall time, each on its
  // thread): from the sampling of its values to its summary, and the part of that inside
  // MuJoCo's step functions (sim::Cell::Profile).
  double trial_seconds = 0.0;
  double physics_seconds = 0.0;
};

// Runs sweep.total_trials() trials (only the shard's, with options.shard) of sweep.max_time (s,
// simulated) each. A trial that loads but cannot run (what CellRun throws) is a result with its
// error; one that does not load stops the sweep (TrialRun::refused). Trials already running
// finish in either case.
TrialRun run_trials(const SweepDefinition& sweep, const TrialRunOptions& options);

}  // namespace smp::montecarlo
