#include "draw.h"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "cli_support.h"
#include "smp/report/part_drawing.h"
#include "smp/sim/mjcf.h"
#include "smp/sim/world_file.h"
#include "smp/skill/overrides.h"

namespace smp::cli {

CLI::App* add_draw(CLI::App& app, DrawArgs& a) {
  CLI::App* d = app.add_subcommand(
      "draw", "draw a world's part and fixture from above and in section (PNG, gnuplot)");
  d->add_option("world", a.world, "world file (worlds/*.yaml)")->required();
  d->add_option("--set", a.sets, "override a world field: section.field=value");
  d->add_option("--out", a.out, "the PNG (default: <world name>_part.png)");
  return d;
}

int draw(const DrawArgs& a) {
  const auto sets = parse_sets("draw", a.sets);
  if (!sets) return kExitBadInput;
  const sim::WorldLoad w = sim::load_world_file(a.world, skill::split_overrides(*sets).world);
  if (print_diagnostics(w.diagnostics)) return kExitBadInput;
  const sim::WorldConfig& c = *w.world;
  const geometry::PartGeometry g = sim::make_part_geometry(c);
  // Everything in the fixture frame (the mating face's centre, no yaw): the plug as commanded at
  // the start (start.position and start.rotation, without the unknown error) and seated.
  const double angle = c.start.rotation.norm();
  const Quat turn =
      angle > 0.0 ? Quat(Eigen::AngleAxisd(angle, c.start.rotation / angle)) : Quat::Identity();
  const Pose start(c.start.position, turn);
  const std::filesystem::path png =
      a.out.empty() ? std::filesystem::path(w.name + "_part.png") : std::filesystem::path(a.out);
  const std::string title =
      fmt::format("{} ({}): depth {:g} mm; mating face {:g} mm above the table", g.name, w.name,
                  1e3 * g.depth, 1e3 * g.mating_face_height);
  try {
    report::draw_part(g, start, title, png);
  } catch (const std::runtime_error& e) {  // GnuplotError, or a file not written
    print_error("draw", e.what());
    return kExitFailure;
  }
  fmt::print("{}\n", png.string());
  return kExitSuccess;
}

}  // namespace smp::cli
