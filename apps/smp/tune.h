#pragma once
// `smp tune TUNEFILE [-j N] [--out DIR] [--resume DIR] [--trials N] [--evaluations N]
// [--held-out N]`: searches a skill's parameters for the fastest skill that keeps its success
// (docs/tuning.md): pagmo2's CMA-ES over the tune file's ranges, each candidate on the same
// training trials (montecarlo::run_tune), a progress line per generation on stdout, tune.csv,
// checkpoint.json, best.yaml, summary.json and convergence.png into DIR (default
// runs/<tune>-<timestamp>/), then the best candidate on the held-out trials. --trials,
// --evaluations and --held-out replace the file's numbers (a quick check of a tune file). Exit 0
// when the best candidate meets the constraint on the training trials, 1 when none did (the best
// found is reported as infeasible) or a trial could not run, 2 for bad input, 3 when an output
// could not be written, 130 after Ctrl-C (the checkpoint written; it says how to resume).
#include <CLI/CLI.hpp>
#include <string>

namespace smp::cli {

inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as a shell reports it

struct TuneArgs {
  std::string file;
  int jobs = 0;         // 0: every core
  std::string out;      // empty: runs/<tune>-<timestamp>, or the --resume folder
  std::string resume;   // a stopped tune's folder
  int trials = 0;       // 0: the file's training trials per evaluation
  int evaluations = 0;  // 0: the file's budget of evaluations
  int held_out = 0;     // 0: the file's held-out trials
  bool figures = true;
  bool quiet = false;
};

CLI::App* add_tune(CLI::App& app, TuneArgs& args);
int tune(const TuneArgs& args);

}  // namespace smp::cli
