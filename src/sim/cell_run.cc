#include "smp/sim/cell_run.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "smp/control/lockstep.h"

namespace smp::sim {
namespace {

const WorldConfig& checked(const WorldConfig& world, const SkillDefinition& skill) {
  if (std::abs(world.physics.control_period - skill.control_period) > 1e-12) {
    throw std::invalid_argument(
        fmt::format("the skill's control period {:g} s differs from the world's {:g} s",
                    skill.control_period, world.physics.control_period));
  }
  return world;
}

}  // namespace

CellRun::CellRun(SkillDefinition skill, const WorldConfig& world)
    : cell_(checked(world, skill)),
      sensing_(skill.sensing),
      skill_(std::move(skill)),
      cycle_(cell_, sensing_, skill_, kDefaultMaxSettle, world.supervisor) {}

RunSummary CellRun::run(double max_time, const Observer& observe,
                        const volatile std::sig_atomic_t* stop) {
  double peak_force = 0.0;  // N
  const LockstepResult r = run_lockstep(
      cycle_, cell_, max_time,
      [&](const ControlCycle& c) {
        if (c.phase() != CyclePhase::kSettling && c.skill_started())
          peak_force = std::max(peak_force, skill_.bus().wrench.force().norm());
        if (observe) observe(c, cell_);
      },
      stop);
  RunSummary s = summarize(cycle_);  // a supervisor fault ends the run as a failure
  if (r.stopped) {
    s.result = "failure";
    s.reason = "interrupted";
  }
  s.seed = cell_.config().seed;
  s.sim_time_s = skill_.bus().t;
  s.wall_time_s = r.wall_time;
  s.seated = cell_.seated();
  s.insertion_depth_m = cell_.insertion_depth();
  s.peak_force_n = peak_force;
  return s;
}

}  // namespace smp::sim
