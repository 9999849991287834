#pragma once
// The cell's servo fitted to a robot's identification run (skills/identify_servo.yaml): the one
// world field that sets how fast the cell's servo follows a command (the cartesian servo's weld
// time constant, an arm's joint bandwidth) and the controller's latency (servo.dead_time), found
// by replaying the run's written twists through the cell (cell_replay.h) over a grid of the field
// and comparing the twists the cell measures with the robot's. The latency is a delay of the
// command, so the cell with it measures what the cell without it does, that much later: it is
// fitted as a shift of each replay by whole rows, refined between rows by a parabola.
//
// Each state visit in which an axis's written twist changes (a step, a dither) is a segment of
// that axis, its window the visit and `tail` after it; each segment is fitted alone, and the
// spread of the segments' values is the fit's uncertainty: the standard error of their mean,
// per axis and pooled over the axes (the cell has one value for all six).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "smp/identify/cell_replay.h"
#include "smp/identify/identification_trace.h"
#include "smp/sim/world_config.h"

namespace smp::identify {

// The world field the fit varies, on a log-spaced grid (SI values, increasing).
struct ServoParameter {
  std::string field;         // "servo.weld_timeconst" or "arm.joint_bandwidth"
  std::string unit;          // what it is printed in: "ms", "Hz"
  double unit_scale = 1.0;   // SI per printed unit
  std::vector<double> grid;  // SI
  void apply(sim::WorldConfig& world, double value) const;  // sets the field
};
// The field of the world's robot, its grid of `points` (>= 3) over the field's plausible range:
// the weld's time constant 0.5-50 ms (no less than MuJoCo's floor, two physics steps), the
// joints' bandwidth 2-100 Hz.
ServoParameter servo_parameter(const sim::WorldConfig& world, int points);

struct FitOptions {
  int grid_points = 25;        // >= 3
  double tail = 0.1;           // s, of a segment's window after its visit
  double max_dead_time = 0.1;  // s, the longest latency tried (servo.dead_time's range)
  int threads = 2;             // replays at once
  // Called after each replay (from the thread that ran it, one at a time): done of total.
  std::function<void(int done, int total)> progress;
};

struct SegmentFit {
  std::string state;       // the visit's state
  int axis = 0;            // 0-5: x y z rx ry rz
  double value = 0.0;      // SI, the field
  double dead_time = 0.0;  // s
  bool at_edge = false;    // the best value is the grid's first or last
};

struct AxisFit {
  int segments = 0;
  double value = 0.0, value_se = 0.0;          // SI: the mean of the segments', its standard error
  double dead_time = 0.0, dead_time_se = 0.0;  // s
  // Variance accounted for: 1 - sum(measured - cell)^2 / sum(measured)^2 over the axis's
  // windows, with the cell at this axis's own fit, and at the pooled fit.
  double vaf = 0.0, vaf_pooled = 0.0;
};

struct ServoFit {
  ServoParameter parameter;
  std::vector<SegmentFit>
      segments;                 // every segment found (an axis with one is left out of the pool)
  std::array<AxisFit, 6> axes;  // segments 0: the axis was not excited
  double value = 0.0, value_se = 0.0;          // SI, pooled over the excited axes' segments
  double dead_time = 0.0, dead_time_se = 0.0;  // s
  int pooled_segments = 0;                     // how many that is
  // What a user must know before using the values: an axis not excited; an axis whose value is
  // apart from the pooled by more than 3 sigma and 5 %; an axis the cell accounts for less than
  // 90 % of at the pooled fit; segments at the grid's end.
  std::vector<std::string> warnings;
  CellReplay replay;  // the replay at the grid's value nearest the pooled fit, not yet shifted
  int shift = 0;      // rows: the pooled dead time, rounded
};

// @throw std::runtime_error naming the trace when fewer than two segments of any axis are found
// (not an identification run), what the Cell throws for a bad world, std::invalid_argument for
// bad options.
ServoFit fit_servo(const sim::WorldConfig& world, const IdentificationTrace& trace,
                   const FitOptions& options = {});

}  // namespace smp::identify
