#pragma once
// The lockstep runner for simulated worlds: the control cycle at its period and the physics
// advanced by exactly that period between cycles, in simulated time only, as fast as the
// machine allows. Between cycles (outside the cycle itself) an observer may record the cycle.
#include <functional>

#include "smp/control/cycle.h"

namespace smp {

struct LockstepResult {
  std::int64_t cycles = 0;
  double sim_time = 0.0;    // s, simulated
  double wall_time = 0.0;   // s
  bool finished = false;    // the skill reached a final state
  bool faulted = false;     // the supervisor stopped it (neither: the time limit ran out)
};

// Runs until the skill finishes, the supervisor faults, or max_time (s, simulated) passes.
// `observe` (may be empty) is called after every cycle.
LockstepResult run_lockstep(ControlCycle& cycle, SimulatedRobot& world, double max_time,
                            const std::function<void(const ControlCycle&)>& observe = {});

}  // namespace smp
