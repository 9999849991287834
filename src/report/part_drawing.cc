#include "smp/report/part_drawing.h"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "smp/files/write_file.h"
#include "smp/geometry/shape_outline.h"
#include "smp/report/gnuplot.h"

namespace smp::report {
namespace {

namespace fs = std::filesystem;
using geometry::Polygon;
using geometry::Vec2;

// Polygons as gnuplot data in mm, each closed and followed by a blank line.
std::string polygons_mm(const std::vector<Polygon>& polygons) {
  std::string out;
  auto it = std::back_inserter(out);
  for (const Polygon& p : polygons) {
    if (p.size() < 2) continue;
    for (const Vec2& v : p) fmt::format_to(it, "{} {}\n", 1e3 * v.x(), 1e3 * v.y());
    fmt::format_to(it, "{} {}\n\n", 1e3 * p.front().x(), 1e3 * p.front().y());
  }
  return out;
}

struct Views {
  std::vector<Polygon> top, side;
};

Views views(const std::vector<geometry::Shape>& shapes, const Pose& place) {
  Views v;
  for (const geometry::Shape& s : shapes) {
    v.top.push_back(geometry::top_outline(s, place));
    v.side.push_back(geometry::section_at_y0(s, place));
  }
  return v;
}

// m, fixture frame: how far the shapes placed at `place` reach along the unit vector u.
double reach(const std::vector<geometry::Shape>& shapes, const Pose& place, const Vec3& u) {
  return geometry::support(shapes, place.orientation.conjugate() * u) + u.dot(place.position);
}

// The drawing's extents and the dimensions it labels, mm, in the fixture frame.
struct Dimensions {
  Vec3 low, high;            // of everything drawn, less the table
  Vec3 plug_low, plug_high;  // of the plug at the start
  Vec3 tip_low, tip_high;    // of its shapes that reach its tip (what goes into the hole)
  double depth = 0.0;        // of the seated tip below the mating face
  double face_height = 0.0;  // of the mating face above the table
};

Dimensions dimensions(const geometry::PartGeometry& g, const Pose& start) {
  Dimensions d;
  for (int i = 0; i < 3; ++i) {
    const Vec3 u = Vec3::Unit(i);
    d.plug_low[i] = -1e3 * reach(g.plug, start, -u);
    d.plug_high[i] = 1e3 * reach(g.plug, start, u);
    d.low[i] = std::min(d.plug_low[i], -1e3 * reach(g.fixture, Pose(), -u));
    d.high[i] = std::max(d.plug_high[i], 1e3 * reach(g.fixture, Pose(), u));
  }
  std::vector<geometry::Shape> tip;
  const double lowest = -geometry::support(g.plug, -Vec3::UnitZ());
  for (const geometry::Shape& s : g.plug)
    if (-geometry::support(s, -Vec3::UnitZ()) < lowest + 0.1e-3) tip.push_back(s);
  for (int i = 0; i < 3; ++i) {
    d.tip_low[i] = -1e3 * reach(tip, start, -Vec3::Unit(i));
    d.tip_high[i] = 1e3 * reach(tip, start, Vec3::Unit(i));
  }
  d.depth = 1e3 * g.depth;
  d.face_height = 1e3 * g.mating_face_height;
  return d;
}

// A gnuplot dimension line from a to b (first coordinates, mm) labelled `what` and its length.
std::string dimension(const Vec2& a, const Vec2& b, bool vertical, const char* what = "") {
  const Vec2 mid = 0.5 * (a + b);
  return fmt::format(
      "set arrow from {},{} to {},{} heads size screen 0.006,90 lw 1 lc rgb '#404040' front\n"
      "set label '{}{:.2f} mm' at {},{} {} offset {} tc rgb '#404040' front\n",
      a.x(), a.y(), b.x(), b.y(), what, (b - a).norm(), mid.x(), mid.y(),
      vertical ? "rotate by 90 center" : "center", vertical ? "-0.8,0" : "0,-0.8");
}

// The gnuplot script: two panels, top view and section, sharing the legend's meaning.
std::string script(const std::string& terminal, const std::string& png, const std::string& title,
                   const Dimensions& d, const Vec3& tip_mm) {
  const double table_z_mm = -d.face_height, gap = 2.0;  // mm, from the drawing to a dimension
  std::string s;
  auto it = std::back_inserter(s);
  fmt::format_to(it,
                 "set terminal {} size 1400,640 font ',11'\nset termoption noenhanced\n"
                 "set output {}\n",
                 terminal, gnuplot::quoted(png));
  fmt::format_to(it, "set multiplot layout 1,2 title {}\n", gnuplot::quoted(title));
  fmt::format_to(it, "set size ratio -1\nset grid lc rgb '#e0e0e0'\nset key below\n");
  const auto panel = [&](const char* name, const char* xlabel, const char* ylabel,
                         const char* suffix, bool side) {
    fmt::format_to(it, "set title '{}'\nset xlabel '{}'\nset ylabel '{}'\n", name, xlabel, ylabel);
    fmt::format_to(it, "unset arrow\nunset label\n");
    // The fixture frame's axes at the mating face's centre, 5 mm long.
    fmt::format_to(it, "set arrow from 0,0 to 5,0 lw 2 lc rgb '#d62728' front\n");
    fmt::format_to(it, "set arrow from 0,0 to 0,5 lw 2 lc rgb '{}' front\n",
                   side ? "#1f77b4" : "#2ca02c");
    fmt::format_to(it, "set label 'x' at 5.4,0 tc rgb '#d62728' front\n");
    fmt::format_to(it, "set label '{}' at 0,5.6 tc rgb '{}' front\n", side ? "z" : "y",
                   side ? "#1f77b4" : "#2ca02c");
    const double tip_v = side ? tip_mm.z() : tip_mm.y();
    fmt::format_to(it, "set label 'tool point (start)' at {},{} offset 1,0.6 front\n", tip_mm.x(),
                   tip_v);
    // The top view: the plug's tip (what goes in) along x below, along y to the right. The
    // section: the plug's width below, its height to the right, and to the left the seated
    // depth and the mating face's height.
    const double bottom = side ? table_z_mm - gap : d.low.y() - gap;
    const Vec3& low = side ? d.plug_low : d.tip_low;
    const Vec3& high = side ? d.plug_high : d.tip_high;
    const char* what = side ? "" : "tip ";
    fmt::format_to(it, "{}", dimension(Vec2(low.x(), bottom), Vec2(high.x(), bottom), false, what));
    const int v = side ? 2 : 1;
    fmt::format_to(
        it, "{}",
        dimension(Vec2(d.high.x() + gap, low[v]), Vec2(d.high.x() + gap, high[v]), true, what));
    if (side) {
      fmt::format_to(
          it, "{}",
          dimension(Vec2(d.low.x() - gap, -d.depth), Vec2(d.low.x() - gap, 0), true, "depth "));
      fmt::format_to(it, "{}",
                     dimension(Vec2(d.low.x() - 3 * gap, table_z_mm), Vec2(d.low.x() - 3 * gap, 0),
                               true, "face "));
      fmt::format_to(it, "set arrow from {},0 to 0,0 nohead dt 3 lc rgb '#404040' back\n",
                     d.low.x() - 3 * gap);
      fmt::format_to(it, "set arrow from {0},{1} to 0,{1} nohead dt 3 lc rgb '#404040' back\n",
                     d.low.x() - gap, -d.depth);
    }
    const double low_v = side ? table_z_mm : d.low.y(), high_v = d.high[v];
    fmt::format_to(it, "set xrange [{}:{}]\nset yrange [{}:{}]\n", d.low.x() - 4 * gap - 2,
                   d.high.x() + 2 * gap + 2, low_v - 2 * gap - 1, high_v + gap + 1);
    if (side)
      fmt::format_to(it,
                     "set arrow from graph 0, first {0} to graph 1, first {0} nohead lw 2 "
                     "lc rgb '#8c564b' back\nset label 'table' at graph 0.98, first {0} right "
                     "offset 0,-0.8\n",
                     table_z_mm);
    fmt::format_to(it,
                   "plot 'fixture_{0}.dat' with filledcurves closed fc rgb '#c8c8c8' fs solid "
                   "border lc rgb '#707070' title 'fixture', \\\n"
                   "     'seated_{0}.dat' with lines lw 1.2 dt 2 lc rgb '#2ca02c' title 'plug, "
                   "seated', \\\n"
                   "     'start_{0}.dat' with lines lw 1.6 lc rgb '#1f77b4' title 'plug at the "
                   "start (nominal)', \\\n"
                   "     '-' with points pt 7 ps 1.4 lc rgb '#d62728' notitle\n{1} {2}\ne\n",
                   suffix, tip_mm.x(), tip_v);
  };
  panel("seen from above", "x (mm)", "y (mm)", "top", false);
  panel("section at y = 0", "x (mm)", "z (mm)", "side", true);
  fmt::format_to(it, "unset multiplot\n");
  return s;
}

}  // namespace

void draw_part(const geometry::PartGeometry& g, const Pose& start, const std::string& title,
               const fs::path& png, const std::string& gnuplot) {
  const Pose seated(Vec3(0, 0, -g.depth), Quat::Identity());
  const Views fixture = views(g.fixture, Pose()), at_start = views(g.plug, start),
              in = views(g.plug, seated);
  const gnuplot::WorkFolder folder;
  const fs::path& work = folder.path();
  files::write_file_atomically((work / "fixture_top.dat").string(), polygons_mm(fixture.top));
  files::write_file_atomically((work / "fixture_side.dat").string(), polygons_mm(fixture.side));
  files::write_file_atomically((work / "start_top.dat").string(), polygons_mm(at_start.top));
  files::write_file_atomically((work / "start_side.dat").string(), polygons_mm(at_start.side));
  files::write_file_atomically((work / "seated_top.dat").string(), polygons_mm(in.top));
  files::write_file_atomically((work / "seated_side.dat").string(), polygons_mm(in.side));
  const gnuplot::Terminal t = gnuplot::find_terminal(gnuplot);
  const fs::path target = fs::absolute(png);
  files::write_file_atomically(
      (work / "draw.gp").string(),
      script(t.name, target.string(), title, dimensions(g, start), 1e3 * start.position));
  gnuplot::draw(gnuplot, work, work / "draw.gp", target);
}

}  // namespace smp::report
