#pragma once
// `smp sweep compare REF OTHER... [--markdown FILE]`: compares sweep runs of the same trials
// (output folders holding results.csv: the same sweep's trials and seeds, run where one thing
// differs, e.g. physics.timestep) with the reference REF, row by row (montecarlo/sweep_compare.h):
// success with its interval, false goals, goal times and peak forces, the share of trials that
// ended the same way, McNemar's test on the paired outcomes and Kolmogorov-Smirnov tests on the
// goal times and peak forces, and which drawn values differ. Prints the table (Markdown) and a
// verdict per run (the same as the reference, or DIFFERS from it); --markdown also writes the
// table to FILE. Exit 0 when no run differs from the reference at 5 %, 1 when one does, 2 for a
// folder that is not a sweep's output or runs of other trials.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace smp::cli {

struct SweepCompareArgs {
  std::string reference;            // output folder
  std::vector<std::string> others;  // output folders
  std::string markdown;             // empty: no file
};

// Adds `compare` under the `sweep` subcommand.
CLI::App* add_sweep_compare(CLI::App& sweep, SweepCompareArgs& args);
int sweep_compare(const SweepCompareArgs& args);

}  // namespace smp::cli
