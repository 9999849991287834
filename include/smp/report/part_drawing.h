#pragma once
// A part and its fixture drawn (docs/parts.md's figures, `smp draw`): seen from above and cut
// through the hole's axis at y = 0, in mm in the fixture frame, the plug at a start pose and
// seated, the tool point, the fixture frame's axes, the table, the tip's size, the seated depth
// and the mating face's height dimensioned. Drawn with gnuplot as PNG. Reporting only.
#include <filesystem>
#include <string>

#include "smp/geometry/part_geometry.h"
#include "smp/spatial/pose.h"

namespace smp::report {

// Draws `g` into `png`: the plug at `start` (task frame = fixture frame: the mating face's
// centre, no yaw) and seated at g.depth, under `title`. Its gnuplot data and script are written
// into a temporary folder, removed after.
// @throw GnuplotError (gnuplot missing or failing), std::runtime_error (a file not written).
void draw_part(const geometry::PartGeometry& g, const Pose& start, const std::string& title,
               const std::filesystem::path& png, const std::string& gnuplot = "gnuplot");

}  // namespace smp::report
