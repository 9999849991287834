#pragma once
// Values a world file may hold but with which the cell cannot do what they ask: a part heavier
// than the grasp can hold, grasp springs too stiff for the physics step, a start off the table,
// a sensor whose noise trips the supervisor. Each is a warning at load, at the field it is
// about (the run goes ahead: the values are valid, only far from what the cell can do).
#include <vector>

#include "smp/config/fields.h"
#include "smp/sim/world_config.h"

namespace smp::sim {

std::vector<config::FieldProblem> world_plausibility_problems(const WorldConfig& c);

// s: the coarsest physics step whose results the timestep study found the same as at 0.125 ms
// for this part kind (docs/results.md, "Which timestep": success, goal times and peak forces of
// its goal and physics-drawn sweeps). A world with a coarser step is warned.
double converged_timestep(geometry::PartKind kind) noexcept;

}  // namespace smp::sim
