#pragma once
// The paper's figures from a run's trace (the CSV TraceRecorder or TraceWriter writes), drawn with
// gnuplot as PNG:
//   fig5a_velocity_commands.png  v_cmd over the run (mm/s and deg/s), the skill states marked
//   fig5b_correlation.png        the correlation value, the goal threshold and pi^2/8
//   fig6a_correlation.png        the correlation over the dithering (Fig. 6: no goal detection)
//   fig6b_cmd_ref.png            v_cmd and v_ref along the dither axis (mm/s)
//   fig6c_force.png              the force feedback fx, fy, fz (N)
// Morrow & Khosla 1995, section 5.2, Figures 5 and 6. gnuplot is a run-time dependency.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "smp/report/gnuplot.h"

namespace smp {

// A trace read back: every column by its header name. Numeric columns hold NaN for empty cells
// (a sensing output before its first value); the `state` column is kept as strings.
struct Trace {
  std::string path;                         // where it was read from (for messages)
  std::vector<std::string> columns;         // header names, file order
  std::vector<std::vector<double>> values;  // values[i] is column i (NaN throughout for `state`)
  std::vector<std::string> states;          // the `state` column, one per row
  std::vector<std::string> header;  // the `# ` comment lines before the header, without "# "

  std::size_t rows() const noexcept { return states.size(); }
  // Index of a column, or -1 when the trace has none of that name.
  int index(std::string_view name) const noexcept;
  bool has(std::string_view name) const noexcept { return index(name) >= 0; }
  // @throw std::runtime_error naming the trace when there is no such column.
  const std::vector<double>& column(std::string_view name) const;
};

// Reads a trace (docs/trace.md). Lines starting with `#` before the header are kept in
// Trace::header. The header must start with `seq,t,state` (TraceRecorder) or `t,state`
// (TraceWriter); every row must have as many cells as the header and every cell but `state`
// must be a number or empty (`t` may not be empty).
// @throw std::runtime_error "FILE:LINE: message" on malformed input, "FILE: ..." if unreadable.
Trace read_trace(const std::string& path);
// The same from text in memory; `name` stands for the file in messages.
Trace parse_trace(std::string_view text, const std::string& name = "<trace>");

struct FigureOptions {
  std::string correlation;          // the correlation column; empty: auto (see correlation_column)
  double threshold = 0.95;          // the goal threshold drawn on the correlation figures
  char axis = 'x';                  // the dither axis of Fig. 6b: 'x', 'y' or 'z'
  bool no_goal_figures = true;      // also draw Fig. 6a-c (meant for a run with goal detection off)
  bool keep_scripts = false;        // leave the gnuplot scripts and data beside the PNGs
  std::string gnuplot = "gnuplot";  // the program to run
  int width = 1000;                 // px, every figure (Fig. 5a is taller: two panels)
  int height = 560;
};

// The correlation column the figures use: options.correlation when set (empty if the trace has
// no such column); else `mated.value` if present; else the first `*.value` column whose
// instance name mentions "corr"; else the first `*.value` column; else empty.
std::string correlation_column(const Trace& trace, const FigureOptions& options);

// Writes the figures into out_dir (created when missing) and returns the files written, PNGs
// first. The correlation figures are left out when the trace has no correlation column and
// none was named. @throw std::runtime_error for a trace without the columns a figure needs, a
// named correlation column that is absent, a bad axis, an unwritable folder; GnuplotError.
std::vector<std::string> write_figures(const Trace& trace, const std::string& out_dir,
                                       const FigureOptions& options = {});

}  // namespace smp
