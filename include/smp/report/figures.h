#pragma once
// The paper's figures from a run's trace (the CSV TraceRecorder writes), drawn with
// gnuplot as PNG:
//   fig5a_velocity_commands.png  v_cmd over the run (mm/s and deg/s), the skill states marked
//   fig5b_correlation.png        the correlation value, the goal threshold and pi^2/8
//   fig6a_correlation.png        the correlation over the dithering (Fig. 6: no goal detection)
//   fig6b_cmd_ref.png            v_cmd and v_ref along the correlated dither's axis (mm/s)
//   fig6c_force.png              the force feedback fx, fy, fz (N)
// The goal figures (5b, 6a, 6b) follow the skill the trace was recorded with (its header's
// skill file, report/skill_correlations.h): one set per correlation instance, with its own
// threshold and its dither's axis. A skill with several correlation instances gets
// fig5b_correlation_<instance>.png, fig6a_correlation_<instance>.png and
// fig6b_cmd_ref_<instance>.png for each; with one, the names above.
//   truth.png                    ground truth (a simulated run's truth.* columns): the part's
//                                depth (seated spans shaded), lateral offset and tilt, and |f|
// Morrow & Khosla 1995, section 5.2, Figures 5 and 6. gnuplot is a run-time dependency.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "smp/report/gnuplot.h"
#include "smp/trace/trace_reader.h"

namespace smp::report {

// Each of correlation, threshold and axis, when given, wins over what the trace's skill says.
struct FigureOptions {
  std::string correlation;          // the correlation column; empty: the skill's (goal_figures)
  std::optional<double> threshold;  // the goal threshold drawn; none: the skill's, else 0.95
  std::optional<char> axis;         // the dither axis of Fig. 6b, 'x', 'y' or 'z'; none: the
                                    // correlated dither's, else 'x'
  bool dither_figures = true;      // also draw Fig. 6a-c (meant for a run with goal detection off)
  bool keep_scripts = false;        // leave the gnuplot scripts and data beside the PNGs
  std::string gnuplot = "gnuplot";  // the program to run
  int width = 1000;                 // px, every figure (Fig. 5a is taller: two panels)
  int height = 560;
};

// One correlation's goal figures (5b, 6a and 6b): what they draw.
struct GoalFigure {
  std::string column;       // the correlation column, "mated.value"
  std::string suffix;       // of the file names: "" or "_<instance>" (several instances)
  double threshold = 0.95;  // 1, the goal threshold line
  bool below = true;        // the goal is C going below the threshold (else above)
  char axis = 'x';          // the dither axis of Fig. 6b
};

// The goal figures of a trace, in the skill's instance order:
// - options.correlation set: that column alone (none if the trace has no such column), with the
//   skill's threshold and axis for it when the skill has that instance;
// - else one per correlation instance of the trace's skill (trace_skill) whose column the
//   trace has (none for a skill without one: its `*.value` columns are other outputs);
// - else, for a trace whose header holds no skill that loads, the fallback of an older smp:
//   `mated.value` if present; else the first `*.value` column whose instance name mentions
//   "corr"; else the first `*.value` column; else none.
// options.threshold and options.axis, when set, replace every figure's.
std::vector<GoalFigure> goal_figures(const Trace& trace, const FigureOptions& options);

// The first goal figure's column, empty when there is none.
std::string correlation_column(const Trace& trace, const FigureOptions& options);

// Some figures were drawn and some were not: written() lists the files that were, what() says
// "drew 3 of 5 figures; gnuplot failed to draw fig6c_force.png.part (...)".
class FiguresIncomplete : public GnuplotError {
 public:
  FiguresIncomplete(const std::string& message, std::vector<std::string> written)
      : GnuplotError(message), written_(std::move(written)) {}
  const std::vector<std::string>& written() const noexcept { return written_; }

 private:
  std::vector<std::string> written_;
};

// Writes the figures into out_dir (created when missing) and returns the files written, PNGs
// first. Each PNG is written whole or not at all; a figure gnuplot fails on does not stop the
// others. The correlation figures are left out when goal_figures finds none (no correlation
// column, or a skill without one). @throw std::runtime_error for a trace without the columns a
// figure needs, a named correlation column that is absent, a bad axis, an unwritable folder;
// GnuplotError when gnuplot is missing; FiguresIncomplete when some figures could not be drawn.
std::vector<std::string> write_figures(const Trace& trace, const std::string& out_dir,
                                       const FigureOptions& options = {});

}  // namespace smp::report
