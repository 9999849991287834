#pragma once
// `smp sweep FILE [-j N] [--trials N] [--out DIR] [--traces failed|all]`: runs a sweep file's
// trials (docs/sweeps.md) in the simulated cell on N threads (default: every core) with a
// progress line, and writes results.csv, summary.json and success_vs_<parameter>.png into DIR
// (default runs/<sweep>-<timestamp>/). The trials run through montecarlo::run_trials
// (montecarlo/trial_runner.h), each loaded as a worker reaches it: the first trial's values are
// checked before anything is written, a later trial's bad value stops the sweep when it is
// reached (exit 2). The results are the same whatever N is. --traces then runs the failed (or
// all) trials again, as `smp run` would, into DIR/trials/<trial>/. Exit 0 when every trial ran
// (whatever their results), 1 when a trial could not run, the sweep was interrupted (Ctrl-C: the
// trials done are written) or a trial run again ended otherwise, 2 for bad input.
// The outputs are montecarlo::write_sweep_outputs's and write_sweep_figures's
// (montecarlo/sweep_outputs.h). `--shard K/N` (or slurm, k8s: montecarlo/shard_choice.h) runs
// only the trials i with i % N == K - 1 and writes shard.json beside them
// (montecarlo/shard_manifest.h); `smp sweep merge OUT SHARD_OUT...` combines the shards
// (sweep_merge.h, docs/scale-out.md).
// `smp sweep rerun OUT TRIAL` runs one trial again from results.csv's rerun column (sweep_rerun.h).
// `--ursim ROBOT` (a build with UR's client library) runs each trial over UR's protocols in real
// time instead: the trial's world behind an emulated controller, the driver with the robot file
// against it, N of them at once on their own loopback addresses (docs/hardware-ur.md).
#include <CLI/CLI.hpp>
#include <string>

namespace smp::cli {

inline constexpr int kMaxJobs = 1024;  // -j at most

struct SweepArgs {
  std::string file;
  int jobs = 0;     // 0: every core
  int trials = 0;   // 0: the file's
  std::string out;  // empty: runs/<sweep>-<timestamp>
  bool figures = true;
  bool quiet = false;
  std::string traces = "none";  // none, failed, all: trials run again with their trace
  std::string shard;            // empty: every trial; else K/N, slurm or k8s (shard_choice.h)
  // Empty: in the simulated cell, lockstep. Else a UR robot file: every trial in real time over
  // UR's protocols, on an emulated controller of its world (ursweep/emulated_ur_trials.h).
  std::string ursim;
};

CLI::App* add_sweep(CLI::App& app, SweepArgs& args);
int sweep(const SweepArgs& args);

}  // namespace smp::cli
