#pragma once
// The paper's figures from a run's trace (the CSV TraceRecorder writes), drawn with
// gnuplot as PNG:
//   fig5a_velocity_commands.png  v_cmd over the run (mm/s and deg/s), the skill states marked
//   fig5b_correlation.png        the correlation value, the goal threshold and pi^2/8
//   fig6a_correlation.png        the correlation over the dithering (Fig. 6: no goal detection)
//   fig6b_cmd_ref.png            v_cmd and v_ref along the dither axis (mm/s)
//   fig6c_force.png              the force feedback fx, fy, fz (N)
//   truth.png                    ground truth (a simulated run's truth.* columns): the part's
//                                depth (seated spans shaded), lateral offset and tilt, and |f|
// Morrow & Khosla 1995, section 5.2, Figures 5 and 6. gnuplot is a run-time dependency.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "smp/report/gnuplot.h"
#include "smp/trace/trace_reader.h"

namespace smp {

struct FigureOptions {
  std::string correlation;          // the correlation column; empty: auto (see correlation_column)
  double threshold = 0.95;          // the goal threshold drawn on the correlation figures
  char axis = 'x';                  // the dither axis of Fig. 6b: 'x', 'y' or 'z'
  bool dither_figures = true;      // also draw Fig. 6a-c (meant for a run with goal detection off)
  bool keep_scripts = false;        // leave the gnuplot scripts and data beside the PNGs
  std::string gnuplot = "gnuplot";  // the program to run
  int width = 1000;                 // px, every figure (Fig. 5a is taller: two panels)
  int height = 560;
};

// The correlation column the figures use: options.correlation when set (empty if the trace has
// no such column); else `mated.value` if present; else the first `*.value` column whose
// instance name mentions "corr"; else the first `*.value` column; else empty.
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
// others. The correlation figures are left out when the trace has no correlation column and
// none was named. @throw std::runtime_error for a trace without the columns a figure needs, a
// named correlation column that is absent, a bad axis, an unwritable folder; GnuplotError when
// gnuplot is missing; FiguresIncomplete when some figures could not be drawn.
std::vector<std::string> write_figures(const Trace& trace, const std::string& out_dir,
                                       const FigureOptions& options = {});

}  // namespace smp
