#pragma once
// A trace's written twists replayed through the simulated cell: a fresh Cell of the world, and
// at each row what the run did in its cycle (read, then write the row's out_* twist, then
// advance to the next row's time; a row on a repeated controller state, with the time of the row
// before, is not advanced to). The identification run is open loop (velocities and dithers
// on a clock), so the replay is what the cell would have done with the robot's commands: with
// the world the run was in, the trace itself, bit for bit.
#include <vector>

#include "smp/identify/identification_trace.h"
#include "smp/sim/world_config.h"

namespace smp::identify {

struct CellReplay {
  std::vector<Twist> twist;         // the cell's measured twist at each row's read
  std::vector<Wrench> true_wrench;  // the true wrench behind the sensor's sample (no errors)
};

// @throw what the Cell throws for a bad world.
CellReplay replay_in_cell(const sim::WorldConfig& world, const IdentificationTrace& trace);

}  // namespace smp::identify
