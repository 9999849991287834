#pragma once
// The lockstep runner for simulated worlds: the control cycle at its period and the physics
// advanced by exactly that period between cycles, in simulated time only, as fast as the
// machine allows. Between cycles (outside the cycle itself) an observer may record the cycle.
#include <csignal>
#include <functional>

#include "smp/control/cycle.h"

namespace smp {

struct LockstepResult {
  std::int64_t cycles = 0;
  double sim_time = 0.0;    // s, simulated
  double wall_time = 0.0;   // s
  bool finished = false;    // the skill reached a final state
  bool faulted = false;     // the supervisor stopped it
  bool stopped = false;     // *stop asked it to (none of the three: the time limit ran out)
};

// Runs until the skill finishes, the supervisor faults, max_time (s, simulated) passes, or
// *stop (may be null; e.g. set by a signal handler) is nonzero at a cycle boundary.
// `observe` (may be empty) is called after every cycle.
LockstepResult run_lockstep(ControlCycle& cycle, SimulatedRobot& world, double max_time,
                            const std::function<void(const ControlCycle&)>& observe = {},
                            const volatile std::sig_atomic_t* stop = nullptr);

}  // namespace smp
