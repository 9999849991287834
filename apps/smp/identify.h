#pragma once
// `smp identify TRACE [--world FILE] [--set section.field=value] [--out DIR] [-j N]`: the cell
// fitted to a robot's identification run (skills/identify_servo.yaml; docs/identify.md). Replays
// the trace's written twists through the cell of the world (given, else the one the trace was
// recorded in) over a grid of its servo's field, and prints per axis the field and the latency
// that make the cell's measured twist the robot's, with their uncertainties and how much of the
// motion the cell then accounts for; and the sensor's sample rate, noise and bias from the still
// rows. Writes DIR/identified.yaml (the world's fields to paste), DIR/identify.json (every
// number) and DIR/identify.png (each axis: commanded, the robot's, the fitted cell's), and
// prints the servo's as --set options. Exit 0; 2 for a bad trace, world or option; 3 when the file
// cannot be written.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace smp::cli {

struct IdentifyArgs {
  std::string trace;
  std::string world;  // empty: the trace's own (its `# world-file:` lines)
  std::vector<std::string> sets;
  std::string out;  // empty: the trace's folder
  int jobs = 2;
  bool quiet = false;
  bool figures = true;  // identify.png
};

CLI::App* add_identify(CLI::App& app, IdentifyArgs& args);
int identify(const IdentifyArgs& args);

}  // namespace smp::cli
