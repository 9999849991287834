#pragma once
// `smp sweep rerun OUT TRIAL [--out DIR] [--video]`: runs one trial of a sweep again, as the
// `rerun` column of OUT/results.csv says (the exact `smp run` command line of that trial), through
// `smp run` itself: trace, summary and figures into DIR (default OUT/trials/<trial>/). Then checks
// that the run reproduced the trial: its result, final state and simulated time equal the row's.
// Exit 0 when the rerun succeeded as the trial did, 1 when it failed as the trial did or did not
// reproduce it, 2 for a missing OUT or results.csv, a trial not in it (messages say what exists),
// a TRIAL that is not a plain whole number, or a rerun cell whose command is not the row's (its
// seed, a drawn value, the time limit, the skill or world of the sweep's summary.json).
#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>

namespace smp::cli {

struct SweepRerunArgs {
  std::string sweep_out;  // the sweep's output folder, holding results.csv
  std::string trial;      // the trial's index, results.csv's `trial` column (digits only)
  std::string out;        // empty: <sweep_out>/trials/<trial>
  bool video = false;     // passed on to smp run's --video
  bool quiet = false;     // only the result lines
};

// Adds `rerun` under the `sweep` subcommand.
CLI::App* add_sweep_rerun(CLI::App& sweep, SweepRerunArgs& args);
int sweep_rerun(const SweepRerunArgs& args);

}  // namespace smp::cli
