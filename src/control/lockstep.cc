#include "smp/control/lockstep.h"

#include <chrono>

namespace smp {

LockstepResult run_lockstep(ControlCycle& cycle, SimulatedRobot& world, double max_time,
                            const std::function<void(const ControlCycle&)>& observe,
                            const volatile std::sig_atomic_t* stop) {
  const auto start = std::chrono::steady_clock::now();
  const double dt = cycle.skill().definition().control_period;
  LockstepResult r;
  while (!cycle.ended() && cycle.time() < max_time) {
    if (stop != nullptr && *stop != 0) {
      r.stopped = true;
      break;
    }
    cycle.step();
    if (observe) observe(cycle);
    world.advance(dt);
  }
  r.cycles = cycle.cycles();
  r.sim_time = cycle.time();
  r.finished = cycle.phase() == CyclePhase::kFinished;
  r.faulted = cycle.phase() == CyclePhase::kFaulted;
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace smp
