#include "smp/report/figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "smp/report/skill_correlations.h"

namespace smp::report {
namespace {

namespace fs = std::filesystem;

constexpr double kFreeCorrelation = kPi * kPi / 8;  // in-phase sines (section 4)
constexpr double kMm = 1e3;                         // m -> mm
constexpr double kDeg = 180.0 / kPi;                // rad -> deg

// ---- figure helpers ------------------------------------------------------------------------

using gnuplot::find_terminal;
using gnuplot::Terminal;

std::string gq(std::string_view s) { return gnuplot::quoted(s); }

struct StateMark {
  double t;
  std::string name;
};

// The start of the run and each state change (the first row in the new state).
std::vector<StateMark> state_marks(const Trace& trace, const std::vector<double>& t) {
  std::vector<StateMark> marks;
  for (std::size_t i = 0; i < trace.rows(); ++i) {
    if (i == 0 || trace.states[i] != trace.states[i - 1]) marks.push_back({t[i], trace.states[i]});
  }
  return marks;
}

bool all_zero(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0 || std::isnan(x); });
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
};

// The right end of a time axis: a little past the last row, so that a state entered at the
// end (the final state) shows its line and name clear of the border.
double padded(double x0, double x1) { return x1 + 0.015 * (x1 - x0); }

// What every figure shares: the data file, the time span, the state marks, the terminal.
struct Context {
  const Trace& trace;
  const FigureOptions& options;
  Terminal terminal;
  fs::path work;          // where the scripts and data are written and gnuplot runs
  std::string data_ref;   // the data file (columns below) as the scripts name it
  std::string source;     // the trace's file name, for titles
  double t0 = 0, t1 = 0;  // the run's time span
  std::vector<StateMark> marks;
};

// Data file columns (1-based, as gnuplot counts).
constexpr int kColT = 1;
constexpr int kColCmdV = 2;    // 2..4 mm/s
constexpr int kColCmdW = 5;    // 5..7 deg/s
constexpr int kColRefV = 8;    // 8..10 mm/s
constexpr int kColForce = 11;  // 11..13 N
constexpr int kColCorr = 14;   // 14.. the goal figures' correlations, in their order

const char* const kAxisColor[3] = {"#1f77b4", "#2ca02c", "#d62728"};
const char* const kAngularColor[3] = {"#9467bd", "#8c564b", "#ff7f0e"};

std::string header(const Context& c, const fs::path& png, int height, std::string_view title) {
  std::string s;
  s += "set encoding utf8\n";
  s += fmt::format("set terminal {} size {},{} noenhanced font 'sans,11'\n", c.terminal.name,
                   c.options.width, height);
  s += fmt::format("set output {}\n", gq(png.string()));
  if (!title.empty()) s += fmt::format("set title {} font ',13'\n", gq(title));
  s += "set grid lc rgb '#dddddd'\nset border lc rgb '#444444'\n";
  // The legend below the plot, clear of the curves and of the state names along the top.
  s += "set key horizontal center bottom at screen 0.5, screen 0.015 box lc rgb '#bbbbbb' samplen "
       "3\n";
  s += "set offsets graph 0, graph 0, graph 0.06, graph 0.06\n";  // curves clear of the border
  s += "set xlabel 'time (s)'\nset lmargin 11\nset rmargin 4\nset bmargin 6\n";
  return s;
}

// Vertical lines at each state change and, when `labels`, each state's name beside its line.
std::string state_lines(const Context& c, double x0, double x1, bool labels) {
  std::string s = "unset arrow\nunset label\n";
  const double span = x1 - x0;
  for (const StateMark& m : c.marks) {
    if (m.t < x0 - 1e-9 || m.t > x1 + 1e-9) continue;
    if (m.t > x0 + 1e-9) {
      s += fmt::format(
          "set arrow from {:.9g}, graph 0 to {:.9g}, graph 1 nohead back dt 2 lw 1.2 lc rgb "
          "'#707070'\n",
          m.t, m.t);
    }
    if (!labels) continue;
    // Rotated names read upward from below the top edge, right of their line; a state begun
    // near the right edge is named left of its line instead.
    const bool left = span > 0 && m.t > x0 + 0.96 * span;
    s += fmt::format(
        "set label {} at {:.9g}, graph 0.98 rotate by 90 right offset char {},0 "
        "font ',10' tc rgb '#303030' front\n",
        gq(m.name), m.t, left ? "-0.9" : "0.9");
  }
  return s;
}

// The states that began before x0 but still run at x0: named at the left edge.
std::string state_at_left_edge(const Context& c, double x0) {
  const StateMark* current = nullptr;
  for (const StateMark& m : c.marks) {
    if (m.t <= x0 + 1e-9) current = &m;
  }
  if (current == nullptr || current->t >= x0 - 1e-9) return "";
  return fmt::format(
      "set label {} at {:.9g}, graph 0.98 rotate by 90 right offset char 0.9,0 "
      "font ',10' tc rgb '#303030' front\n",
      gq(current->name), x0);
}

std::string free_text(const Context& c) {
  return c.terminal.unicode ? fmt::format("π²/8 = {:.3f} (free motion)", kFreeCorrelation)
                            : fmt::format("pi^2/8 = {:.3f} (free motion)", kFreeCorrelation);
}

// Runs a script in the work folder (kept scripts name their files relative to it).
void run_gnuplot(const Context& c, const fs::path& script, const fs::path& png) {
  gnuplot::draw(c.options.gnuplot, c.work, script, png);
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// A correlation's plot (Fig. 5b and 6a), from data column `col`: values, threshold, pi^2/8,
// where it first crossed the threshold the way the goal does.
std::string correlation_plot(const Context& c, const GoalFigure& g, int col, double x0, double x1) {
  const std::vector<double>& t = c.trace.column("t");
  const std::vector<double>& v = c.trace.column(g.column);
  Range r;
  r.add(0.0);
  r.add(1.4);
  r.add(g.threshold);
  std::size_t valued = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (t[i] >= x0 - 1e-9 && t[i] <= x1 + 1e-9 && std::isfinite(v[i])) r.add(v[i]), ++valued;
  }
  const double pad = 0.06 * (r.hi - r.lo);
  std::string s = fmt::format("set xrange [{:.9g}:{:.9g}]\nset yrange [{:.9g}:{:.9g}]\n", x0,
                              padded(x0, x1), r.lo - pad, r.hi + pad);
  s += fmt::format("set ylabel {}\n", gq("correlation C (dimensionless)"));
  s += state_lines(c, x0, padded(x0, x1), true) + state_at_left_edge(c, x0);
  // The first value past the threshold (after one short of it: a crossing).
  bool armed = false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || t[i] < x0 - 1e-9 || t[i] > x1 + 1e-9) continue;
    if (g.below ? v[i] >= g.threshold : v[i] <= g.threshold)
      armed = true;
    else if (armed) {
      const bool left = t[i] > x0 + 0.7 * (x1 - x0);  // keep the text inside the plot
      s += fmt::format(
          "set label {} at {:.9g},{:.9g} {} point pt 7 ps 1.2 lc rgb '#d62728' offset char {},-1.2 "
          "font ',10' front\n",
          gq(fmt::format("{} {:g} at {:.3f} s", g.below ? "below" : "above", g.threshold, t[i])),
          t[i], v[i], left ? "right" : "left", left ? "-1" : "1");
      break;
    }
  }
  if (valued == 0) {
    s += fmt::format("set label {} at graph 0.5, graph 0.5 center font ',12' front\n",
                     gq(fmt::format("no value of {} in this time span", g.column)));
  }
  s += "plot ";
  if (valued > 0) {
    s += fmt::format("{} using {}:{} with lines lw 1.8 lc rgb '#1f77b4' title {}, \\\n     ",
                     gq(c.data_ref), kColT, col, gq(g.column));
  }
  s += fmt::format("{:.9g} with lines lw 1.6 dt 2 lc rgb '#d62728' title {}, \\\n     ",
                   g.threshold, gq(fmt::format("goal threshold {:g}", g.threshold)));
  s += fmt::format("{:.9g} with lines lw 1.6 dt 4 lc rgb '#2ca02c' title {}\n", kFreeCorrelation,
                   gq(free_text(c)));
  return s;
}

// The part's true motion (a simulated run's truth.* columns): its depth in the hole with the
// spans ground truth calls seated shaded, its lateral offset from the hole's axis and its tilt,
// and the sensed force beside them; the states marked on every panel. Data: t, depth (mm),
// offset (mm), tilt (deg), |f| (N), seated (0/1), the tip below the mating face (mm, signed).
bool has_truth(const Trace& trace) {
  for (const char* n :
       {"truth.depth", "truth.x", "truth.y", "truth.z", "truth.tilt", "truth.seated"})
    if (!trace.has(n)) return false;
  return true;
}

std::string truth_data(const Trace& trace) {
  const auto& t = trace.column("t");
  const auto &depth = trace.column("truth.depth"), &x = trace.column("truth.x"),
             &y = trace.column("truth.y"), &z = trace.column("truth.z"),
             &tilt = trace.column("truth.tilt"), &seated = trace.column("truth.seated"),
             &fx = trace.column("fx"), &fy = trace.column("fy"), &fz = trace.column("fz");
  std::string out =
      "# t (s), depth (mm), lateral offset (mm), tilt (deg), |f| (N), seated, tip below the "
      "mating face (mm)\n";
  for (std::size_t i = 0; i < trace.rows(); ++i)
    out += fmt::format("{:.9g} {:.6g} {:.6g} {:.6g} {:.6g} {:g} {:.6g}\n", t[i], depth[i] * kMm,
                       std::hypot(x[i], y[i]) * kMm, tilt[i] * kDeg,
                       std::sqrt(fx[i] * fx[i] + fy[i] * fy[i] + fz[i] * fz[i]), seated[i],
                       -z[i] * kMm);
  return out;
}

// Shaded spans of the time axis where ground truth says seated.
std::string seated_spans(const Trace& trace) {
  const auto& t = trace.column("t");
  const auto& seated = trace.column("truth.seated");
  std::string s = "unset object\n";
  for (std::size_t i = 0; i < trace.rows(); ++i) {
    if (seated[i] != 1.0 || (i > 0 && seated[i - 1] == 1.0)) continue;
    std::size_t j = i;
    while (j + 1 < trace.rows() && seated[j + 1] == 1.0) ++j;
    s += fmt::format(
        "set object rect from {:.9g}, graph 0 to {:.9g}, graph 1 behind fc rgb '#c7e9c0' fs "
        "solid 0.6 noborder\n",
        t[i], t[j] > t[i] ? t[j] : t[i] + 1e-3);
  }
  return s;
}

std::string truth_script(const Context& c, const std::string& data) {
  const std::string range = fmt::format("set xrange [{:.9g}:{:.9g}]\n", c.t0, padded(c.t0, c.t1));
  std::string s =
      fmt::format("set multiplot layout 3,1 title {} font ',13'\n",
                  gq(fmt::format("the part's true motion, ground truth ({})", c.source)));
  s += range + "set key default\nset key inside right top box lc rgb '#bbbbbb' samplen 2.5\n";
  s += seated_spans(c.trace);
  // The states named on the top panel, their lines on all three.
  const auto panel = [&](const char* ylabel, int index, const std::string& plot) {
    const bool last = index == 2;
    std::string p = state_lines(c, c.t0, padded(c.t0, c.t1), index == 0);
    p += fmt::format("set ylabel {}\n", gq(ylabel));
    p += last ? "set xlabel 'time (s)'\nset tmargin 1\nset bmargin 4\n"
              : "unset xlabel\nset tmargin 2\nset bmargin 1\n";
    return p + "plot " + plot + "\n";
  };
  s +=
      panel("depth in the hole (mm)", 0,
            fmt::format("{0} using 1:2 with lines lw 1.8 lc rgb '#1f77b4' title 'depth in the hole "
                        "(shaded: seated)', \\\n     {0} using 1:7 with lines lw 1.2 dt 2 lc rgb "
                        "'#505050' title 'tip below the mating face (negative: above it)'",
                        gq(data)));
  s += panel("offset (mm), tilt (deg)", 1,
             fmt::format("{0} using 1:3 with lines lw 1.6 lc rgb '#ff7f0e' title 'lateral offset "
                         "from the axis (mm)', \\\n     {0} using 1:4 with lines lw 1.6 lc rgb "
                         "'#9467bd' title 'tilt from the axis (deg)'",
                         gq(data)));
  s += panel("sensed force |f| (N)", 2,
             fmt::format("{} using 1:5 with lines lw 1.4 lc rgb '#d62728' title '|f|, conditioned "
                         "(N)'",
                         gq(data)));
  return s + "unset multiplot\n";
}
}  // namespace

// ---- the figures ---------------------------------------------------------------------------

namespace {

// The column an older smp drew (a trace without its skill): `mated.value`, else a guess.
std::string guessed_correlation(const Trace& trace) {
  if (trace.has("mated.value")) return "mated.value";
  const auto is_value = [](const std::string& c) {
    return c.size() > 6 && c.compare(c.size() - 6, 6, ".value") == 0;
  };
  for (const std::string& c : trace.columns) {
    if (is_value(c) && c.substr(0, c.size() - 6).find("corr") != std::string::npos) return c;
  }
  for (const std::string& c : trace.columns) {
    if (is_value(c)) return c;
  }
  return "";
}

// A file name's part from an instance name: letters, digits, '_' and '-' kept, others '_'.
std::string file_part(const std::string& name) {
  std::string s = name;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
  return s;
}

}  // namespace

std::vector<GoalFigure> goal_figures(const Trace& trace, const FigureOptions& options) {
  std::vector<SkillCorrelation> skill;
  const std::optional<skill::SkillDefinition> def = trace_skill(trace);
  if (def) {
    for (SkillCorrelation& c : skill_correlations(*def))
      if (trace.has(c.column)) skill.push_back(std::move(c));
  }
  const auto figure = [&](const std::string& column, const SkillCorrelation* c) {
    GoalFigure g;
    g.column = column;
    g.threshold = options.threshold.value_or(c != nullptr ? c->threshold : 0.95);
    g.below = c != nullptr ? c->below : true;
    g.axis = options.axis.value_or(c != nullptr && c->axis ? *c->axis : 'x');
    return g;
  };
  std::vector<GoalFigure> out;
  if (!options.correlation.empty()) {
    if (!trace.has(options.correlation)) return out;
    const SkillCorrelation* c = nullptr;
    for (const SkillCorrelation& k : skill)
      if (k.column == options.correlation) c = &k;
    out.push_back(figure(options.correlation, c));
  } else if (!skill.empty()) {
    for (const SkillCorrelation& c : skill) {
      out.push_back(figure(c.column, &c));
      if (skill.size() > 1) out.back().suffix = "_" + file_part(c.instance);
    }
  } else if (const std::string column = guessed_correlation(trace); !def && !column.empty()) {
    // (A skill that has no correlation gets none: its *.value columns are other outputs.)
    out.push_back(figure(column, nullptr));
  }
  return out;
}

std::string correlation_column(const Trace& trace, const FigureOptions& options) {
  const std::vector<GoalFigure> g = goal_figures(trace, options);
  return g.empty() ? "" : g.front().column;
}

std::vector<std::string> write_figures(const Trace& trace, const std::string& out_dir,
                                       const FigureOptions& options) {
  if (options.axis && *options.axis != 'x' && *options.axis != 'y' && *options.axis != 'z') {
    throw std::runtime_error(
        fmt::format("the dither axis must be x, y or z, not '{}'", *options.axis));
  }
  if (options.threshold && !std::isfinite(*options.threshold))
    throw std::runtime_error("the goal threshold must be a number");
  if (options.width < 100 || options.height < 100)
    throw std::runtime_error("figures need at least 100x100 px");
  std::vector<std::string> missing;
  for (const char* c : {"t", "cmd_vx", "cmd_vy", "cmd_vz", "cmd_wx", "cmd_wy", "cmd_wz", "ref_vx",
                        "ref_vy", "ref_vz", "fx", "fy", "fz"}) {
    if (!trace.has(c)) missing.emplace_back(c);
  }
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw std::runtime_error(
        fmt::format("{}: not a trace of a run: no column {}", trace.path, list));
  }
  if (trace.rows() == 0) throw std::runtime_error(trace.path + ": the trace has no rows");
  const std::vector<GoalFigure> goals = goal_figures(trace, options);
  if (!options.correlation.empty() && goals.empty()) {
    throw std::runtime_error(
        fmt::format("{}: no correlation column '{}'", trace.path, options.correlation));
  }

  Context c{trace,
            options,
            find_terminal(options.gnuplot),
            {},
            "figures.dat",
            fs::path(trace.path).filename().string(),
            0,
            0,
            {}};
  const fs::path out(out_dir.empty() ? "." : out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (!fs::is_directory(out)) throw std::runtime_error("cannot create the folder " + out.string());
  std::unique_ptr<gnuplot::WorkFolder> work = options.keep_scripts
                                                  ? std::make_unique<gnuplot::WorkFolder>(out)
                                                  : std::make_unique<gnuplot::WorkFolder>();
  c.work = fs::absolute(work->path());

  const std::vector<double>& t = trace.column("t");
  c.t0 = t.front();
  c.t1 = t.back();
  if (!(c.t1 > c.t0)) c.t1 = c.t0 + 1e-3;
  c.marks = state_marks(trace, t);

  // The data, in display units.
  const fs::path data = c.work / c.data_ref;
  {
    std::FILE* f = std::fopen(data.string().c_str(), "w");
    if (f == nullptr) throw std::runtime_error("cannot write " + data.string());
    const auto col = [&](const char* n) -> const std::vector<double>& { return trace.column(n); };
    const std::vector<double>* series[] = {&col("cmd_vx"), &col("cmd_vy"), &col("cmd_vz"),
                                           &col("cmd_wx"), &col("cmd_wy"), &col("cmd_wz"),
                                           &col("ref_vx"), &col("ref_vy"), &col("ref_vz"),
                                           &col("fx"),     &col("fy"),     &col("fz")};
    const double scale[] = {kMm, kMm, kMm, kDeg, kDeg, kDeg, kMm, kMm, kMm, 1, 1, 1};
    std::vector<const std::vector<double>*> cv;  // the goal figures' correlations
    std::string names;
    for (const GoalFigure& g : goals) {
      cv.push_back(&trace.column(g.column));
      names += (names.empty() ? "" : " ") + g.column;
    }
    fmt::print(f,
               "# {}: t (s), cmd v (mm/s) x y z, cmd w (deg/s) x y z, ref v (mm/s) x y z, f (N) x "
               "y z, {}\n",
               c.source, names.empty() ? "(no correlation)" : names);
    const auto number = [](double v) {
      return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("NaN");
    };
    for (std::size_t i = 0; i < trace.rows(); ++i) {
      std::string row = fmt::format("{:.9g}", t[i]);
      for (std::size_t k = 0; k < 12; ++k) row += " " + number((*series[k])[i] * scale[k]);
      for (const std::vector<double>* v : cv) row += " " + number((*v)[i]);
      if (cv.empty()) row += " NaN";
      row += '\n';
      std::fputs(row.c_str(), f);
    }
    if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + data.string());
  }

  // Each figure is drawn into STEM.png.part and renamed STEM.png once gnuplot has drawn it
  // whole, so a failed figure leaves no empty or cut PNG; one that fails does not stop the
  // others. (A kept script names STEM.png itself, so that it can be run again as it is.)
  std::vector<std::string> pngs, scripts, failures;
  const auto drawn_as = [&](const std::string& stem) {
    return out / (stem + (options.keep_scripts ? ".png" : ".png.part"));
  };
  const auto draw = [&](const std::string& stem, const std::string& script) {
    const fs::path gp = c.work / (stem + ".gp");
    const fs::path png = out / (stem + ".png");
    write_text(gp, script);
    try {
      run_gnuplot(c, gp, drawn_as(stem));
      if (!options.keep_scripts) fs::rename(drawn_as(stem), png);
      pngs.push_back(png.string());
    } catch (const GnuplotError& e) {
      std::error_code ignored;
      fs::remove(drawn_as(stem), ignored);
      failures.push_back(e.what());
    }
    scripts.push_back((out / gp.filename()).string());
  };
  // A PNG as its script names it: beside a kept script, else by its absolute path.
  const auto in_dir = [&](const std::string& stem) {
    return options.keep_scripts ? fs::path(stem + ".png") : fs::absolute(drawn_as(stem));
  };

  // Fig. 5a: v_cmd, linear (mm/s) above angular (deg/s), the states marked on both.
  {
    const int height = options.height * 3 / 2;
    std::string s = header(c, in_dir("fig5a_velocity_commands"), height, "");
    s += fmt::format("set multiplot layout 2,1 title {} font ',13'\n",
                     gq(fmt::format("Fig. 5a: velocity commands v_cmd ({})", c.source)));
    s += fmt::format("set xrange [{:.9g}:{:.9g}]\n", c.t0, padded(c.t0, c.t1));
    s += "set key default\nset key outside right top vertical box lc rgb '#bbbbbb' samplen "
         "2.5\nset rmargin 16\n";
    const char* axes = "xyz";
    for (int panel = 0; panel < 2; ++panel) {
      const bool linear = panel == 0;
      s += state_lines(c, c.t0, padded(c.t0, c.t1), linear);
      s += fmt::format("set ylabel {}\n",
                       gq(linear ? "linear velocity (mm/s)" : "angular velocity (deg/s)"));
      s += linear ? "unset xlabel\nset tmargin 3\nset bmargin 2\n"
                  : "set xlabel 'time (s)'\nset tmargin 1\nset bmargin 4\n";
      std::string plots, zero;
      for (int k = 0; k < 3; ++k) {
        const std::string name = fmt::format("cmd_{}{}", linear ? 'v' : 'w', axes[k]);
        if (all_zero(trace.column(name))) {
          zero += (zero.empty() ? "" : ", ") + name;
          continue;
        }
        plots += fmt::format("{}{} using {}:{} with lines lw 1.4 lc rgb '{}' title {}",
                             plots.empty() ? "" : ", \\\n     ", gq(c.data_ref), kColT,
                             (linear ? kColCmdV : kColCmdW) + k,
                             linear ? kAxisColor[k] : kAngularColor[k], gq(name));
      }
      if (!zero.empty()) {
        s += fmt::format(
            "set label {} at graph 0.01, graph 0.04 left font ',9' tc rgb '#606060' front\n",
            gq("zero throughout: " + zero));
      }
      if (plots.empty()) plots = "0 with lines lw 1.4 lc rgb '#1f77b4' title 'all zero'";
      s += "plot " + plots + "\n";
    }
    s += "unset multiplot\n";
    draw("fig5a_velocity_commands", s);
  }

  // Fig. 5b: the goal detection with each correlation, over the whole run.
  // " mated" in the titles when there are several.
  const auto named = [](const GoalFigure& g) {
    return g.suffix.empty() ? std::string() : " " + g.column.substr(0, g.column.size() - 6);
  };
  for (std::size_t k = 0; k < goals.size(); ++k) {
    const GoalFigure& g = goals[k];
    const std::string stem = "fig5b_correlation" + g.suffix;
    std::string s =
        header(c, in_dir(stem), options.height,
               fmt::format("Fig. 5b: goal detection with correlation{} ({})", named(g), c.source));
    s += correlation_plot(c, g, kColCorr + static_cast<int>(k), c.t0, c.t1);
    draw(stem, s);
  }

  // The part's true motion, for a run in the simulated cell.
  if (has_truth(trace)) {
    write_text(c.work / "truth.dat", truth_data(trace));
    draw("truth",
         header(c, in_dir("truth"), options.height * 2, "") + truth_script(c, "truth.dat"));
  }

  if (options.dither_figures) {
    // Fig. 6 shows the dithering: from the start of the state in which the correlation first
    // has a value (its first period, when it has none yet, included) to the end.
    const auto dither_start = [&](const GoalFigure& g) {
      const std::vector<double>& v = trace.column(g.column);
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (!std::isfinite(v[i])) continue;
        std::size_t j = i;
        while (j > 0 && trace.states[j - 1] == trace.states[i]) --j;
        return t[j];
      }
      return c.t0;
    };
    const auto span = [&](double x0) {
      const double x1 = c.t1 > x0 ? c.t1 : x0 + 1e-3;
      return std::pair{x0, x1};
    };
    const auto range_and_marks = [&](double x0, double x1) {
      return fmt::format("set xrange [{:.9g}:{:.9g}]\n", x0, padded(x0, x1)) +
             state_lines(c, x0, padded(x0, x1), true) + state_at_left_edge(c, x0);
    };
    // Fig. 6b along one axis from x0: v_cmd and v_ref.
    const auto cmd_ref = [&](const std::string& stem, char axis, double x0, const std::string& of) {
      const auto [from, to] = span(x0);
      const int k = axis - 'x';
      std::string s =
          header(c, in_dir(stem), options.height,
                 fmt::format("Fig. 6b: commanded and reference velocity along {}{} ({})", axis, of,
                             c.source));
      s += range_and_marks(from, to);
      s += fmt::format("set ylabel {}\n", gq(fmt::format("velocity along {} (mm/s)", axis)));
      s += fmt::format("plot {} using {}:{} with lines lw 1.6 lc rgb '#1f77b4' title {}, \\\n     ",
                       gq(c.data_ref), kColT, kColCmdV + k,
                       gq(fmt::format("v_cmd {} (cmd_v{})", axis, axis)));
      s += fmt::format("{} using {}:{} with lines lw 1.6 lc rgb '#ff7f0e' title {}\n",
                       gq(c.data_ref), kColT, kColRefV + k,
                       gq(fmt::format("v_ref {} (ref_v{})", axis, axis)));
      draw(stem, s);
    };

    double force_x0 = goals.empty() ? c.t0 : c.t1;  // Fig. 6c: from the first dithering on
    for (const GoalFigure& g : goals) force_x0 = std::min(force_x0, dither_start(g));
    for (std::size_t k = 0; k < goals.size(); ++k) {
      const GoalFigure& g = goals[k];
      const auto [x0, x1] = span(dither_start(g));
      const std::string stem = "fig6a_correlation" + g.suffix;
      std::string s = header(c, in_dir(stem), options.height,
                             fmt::format("Fig. 6a: correlation value{} ({})", named(g), c.source));
      s += correlation_plot(c, g, kColCorr + static_cast<int>(k), x0, x1);
      draw(stem, s);
    }
    for (const GoalFigure& g : goals)
      cmd_ref("fig6b_cmd_ref" + g.suffix, g.axis, dither_start(g),
              g.suffix.empty() ? "" : fmt::format(", the dither of{}", named(g)));
    if (goals.empty()) cmd_ref("fig6b_cmd_ref", options.axis.value_or('x'), c.t0, "");
    {
      const auto [x0, x1] = span(force_x0);
      std::string s = header(c, in_dir("fig6c_force"), options.height,
                             fmt::format("Fig. 6c: force feedback ({})", c.source));
      s += range_and_marks(x0, x1);
      s += "set ylabel 'force (N)'\nplot ";
      for (int k = 0; k < 3; ++k) {
        s += fmt::format("{}{} using {}:{} with lines lw 1.4 lc rgb '{}' title {}",
                         k ? ", \\\n     " : "", gq(c.data_ref), kColT, kColForce + k,
                         kAxisColor[k], gq(fmt::format("f{}", "xyz"[k])));
      }
      s += "\n";
      draw("fig6c_force", s);
    }
  }

  std::vector<std::string> written = pngs;
  if (options.keep_scripts) {
    written.push_back((out / c.data_ref).string());
    written.insert(written.end(), scripts.begin(), scripts.end());
  }
  if (!failures.empty()) {
    std::string message =
        fmt::format("drew {} of {} figures", pngs.size(), pngs.size() + failures.size());
    for (const std::string& f : failures) message += "; " + f;
    throw FiguresIncomplete(message, written);
  }
  return written;
}

}  // namespace smp::report
