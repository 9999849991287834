#pragma once
// `smp plot TRACE [--out DIR] [--threshold X] [--correlation NAME] [--axis x|y|z]`: the paper's
// Figures 5 and 6 from a run's trace as PNG (gnuplot), into DIR (default: the trace's folder).
// The correlation figures follow the skill stored in the trace's header (report/figures.h); the
// options, when given, win. Prints the files written. Exit 0; 2 for a bad input (unreadable or
// malformed trace, unknown correlation column); 1 when gnuplot is missing or fails.
#include <CLI/CLI.hpp>
#include <string>

namespace smp::cli {

struct PlotArgs {
  std::string trace;
  std::string out;  // empty: the trace's folder
  double threshold = 0.95;
  bool threshold_given = false;  // --threshold given; else the skill's, else 0.95
  std::string correlation;       // empty: the skill's correlation instances, else a *.value column
  std::string axis;              // empty: the correlated dither's, else x
  bool keep_scripts = false;
};

// Adds the `plot` subcommand, its options bound to `args`.
CLI::App* add_plot(CLI::App& app, PlotArgs& args);
int plot(const PlotArgs& args);

}  // namespace smp::cli
