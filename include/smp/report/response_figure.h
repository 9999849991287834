#pragma once
// A servo's response drawn (`smp identify`'s identify.png): one panel per axis, over time, what
// was commanded, what the robot measured, and what the fitted cell measured under the same
// commands. Drawn with gnuplot as PNG. Reporting only.
#include <filesystem>
#include <string>
#include <vector>

namespace smp::report {

struct ResponsePanel {
  std::string title;  // "x (mm/s)": the axis and the unit its values are in
  std::vector<double> t, commanded, measured, model;  // s, and the values in the panel's unit
};

// Draws the panels (two per row) into `png` under `title`; `model` names the third line. Its data
// and script are written into a temporary folder, removed after.
// @throw GnuplotError (gnuplot missing or failing), std::runtime_error (a file not written, a
// panel whose series differ in length).
void draw_responses(const std::vector<ResponsePanel>& panels, const std::string& title,
                    const std::string& model, const std::filesystem::path& png,
                    const std::string& gnuplot = "gnuplot");

}  // namespace smp::report
