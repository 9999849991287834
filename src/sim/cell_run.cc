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

namespace {

// The ground truth and the times every summary of a cell run has.
void add_truth(RunSummary& s, const Cell& cell, const SkillMachine& skill, double wall_time,
               double peak_force) {
  s.seed = cell.config().seed;
  s.sim_time_s = skill.bus().t;
  s.wall_time_s = wall_time;
  const CellTruth truth = cell.truth();
  s.seated = truth.seated;
  s.insertion_depth_m = truth.depth;
  s.peak_force_n = peak_force;
}

// After every cycle of either run: the peak |f| (N) of the conditioned wrench while the skill
// runs, then the caller's observer.
void after_cycle(const ControlCycle& c, const Cell& cell, const CellRun::Observer& observe,
                 double& peak_force) {
  if (c.skill_started())
    peak_force = std::max(peak_force, c.skill().bus().wrench.force().norm());
  if (observe) observe(c, cell);
}

}  // namespace

RunSummary CellRun::run(double max_time, const Observer& observe,
                        const volatile std::sig_atomic_t* stop) {
  double peak_force = 0.0;  // N
  const LockstepResult r = run_lockstep(
      cycle_, cell_, max_time,
      [&](const ControlCycle& c) { after_cycle(c, cell_, observe, peak_force); }, stop);
  RunSummary s = summarize(cycle_);  // a supervisor fault ends the run as a failure
  if (r.stopped) {
    s.result = "failure";
    s.reason = "interrupted";
  }
  add_truth(s, cell_, skill_, r.wall_time, peak_force);
  return s;
}

RunSummary CellRun::run_realtime(RealtimeOptions options, const Observer& observe,
                                 const std::function<void(const RealtimeRunner&)>& ready) {
  if (cycle_.cycles() > 0) throw std::logic_error("CellRun::run_realtime: this cell has run");
  double peak_force = 0.0;  // N
  const double dt = skill_.definition().control_period;
  const double timeout = options.watchdog_timeout;  // s
  options.observer = [&](const ControlCycle& c) {
    after_cycle(c, cell_, observe, peak_force);
    cell_.advance(dt);
  };
  RealtimeRunner runner(cycle_, cell_, std::move(options));
  if (ready) ready(runner);
  const RealtimeResult r = runner.run();
  RunSummary s = summarize(cycle_);
  if (r.stopped) {
    s.result = "failure";
    s.reason = "interrupted";
  } else if (r.watchdog_fired) {
    s.result = "failure";
    s.reason = fmt::format("watchdog: no cycle for {:g} s after cycle {}; the cell was halted",
                           timeout, r.watchdog_cycle);
  }
  add_truth(s, cell_, skill_, r.wall_time, peak_force);
  s.realtime = r;
  return s;
}

}  // namespace smp::sim
