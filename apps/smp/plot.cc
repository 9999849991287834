#include "plot.h"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "cli_support.h"
#include "smp/report/figures.h"
#include "smp/report/skill_correlations.h"

namespace smp::cli {

CLI::App* add_plot(CLI::App& app, PlotArgs& args) {
  CLI::App* plot =
      app.add_subcommand("plot", "draw the paper's Figures 5 and 6 from a trace (PNG, gnuplot)");
  plot->add_option("trace", args.trace, "the run's trace (CSV)")->required();
  plot->add_option("--out", args.out, "folder for the figures (default: the trace's folder)");
  plot->add_option("--threshold", args.threshold,
                   "goal threshold drawn on the correlation (default: the skill's, else 0.95)")
      ->each([&args](const std::string&) { args.threshold_given = true; });
  plot->add_option("--correlation", args.correlation,
                   "the correlation column INSTANCE.value (default: each of the skill's "
                   "correlations, else mated.value, else a *.value column)");
  plot->add_option("--axis", args.axis,
                   "the dither axis of Fig. 6b (default: the correlated dither's, else x)")
      ->check(CLI::IsMember({"x", "y", "z"}));
  plot->add_flag("--keep-scripts", args.keep_scripts,
                 "leave the gnuplot scripts and data beside the figures");
  return plot;
}

int plot(const PlotArgs& args) {
  report::FigureOptions options;
  if (args.threshold_given) options.threshold = args.threshold;
  options.correlation = args.correlation;
  if (!args.axis.empty()) options.axis = args.axis[0];
  options.keep_scripts = args.keep_scripts;
  std::string out = args.out;
  if (out.empty()) {
    out = std::filesystem::path(args.trace).parent_path().string();
    if (out.empty()) out = ".";
  }
  try {
    const Trace trace = read_trace_thinned(args.trace, kMaxFigureRows);
    warn_if_last_row_cut("plot", trace);
    if (trace.every > 1)
      fmt::print(stderr,
                 "smp plot: note: {} has {} rows: drawn from every {}th and every "
                 "transition, event and fault\n",
                 args.trace, trace.file_rows, trace.every);
    if (report::correlation_column(trace, options).empty() && options.correlation.empty()) {
      fmt::print(stderr, "smp plot: note: {} {}: no fig5b, fig6a\n", args.trace,
                 report::trace_skill(trace) ? "is of a skill without a correlation instance"
                                            : "has no correlation column (*.value)");
    }
    for (const std::string& f : report::write_figures(trace, out, options)) fmt::print("{}\n", f);
  } catch (const report::GnuplotError& e) {
    print_error("plot", e.what());
    return 1;
  } catch (const std::exception& e) {
    print_error("plot", e.what());
    return 2;
  }
  return 0;
}

}  // namespace smp::cli
