#include "smp/sim/cell_run.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "smp/control/lockstep.h"

namespace smp::sim {
namespace {

const WorldConfig& checked(const WorldConfig& world, const skill::SkillDefinition& skill) {
  if (std::abs(world.physics.control_period - skill.control_period) > 1e-12) {
    throw std::invalid_argument(
        fmt::format("the skill's control period {:g} s differs from the world's {:g} s",
                    skill.control_period, world.physics.control_period));
  }
  return world;
}

}  // namespace

CellRun::CellRun(skill::SkillDefinition skill, const WorldConfig& world, ModelCache* models)
    : cell_(checked(world, skill), models),
      sensing_(skill.sensing),
      skill_(std::move(skill)),
      cycle_(cell_, sensing_, skill_, kDefaultMaxSettle, world.supervisor) {}

namespace {

// The ground truth and the times every summary of a cell run has.
void add_truth(RunSummary& s, const Cell& cell, const skill::SkillMachine& skill, double wall_time,
               double peak_force) {
  s.seed = cell.config().seed;
  s.sim_time_s = skill.bus().t;
  s.wall_time_s = wall_time;
  const CellTruth truth = cell.truth();
  s.seated = truth.seated;
  s.insertion_depth_m = truth.depth;
  s.peak_force_n = peak_force;
}

// What a run watches after every cycle: the peak |f| (N) of the conditioned wrench while the
// skill runs, and when the part left the gripper (s, skill time; NaN: it has not).
struct Watch {
  double peak_force = 0.0;
  double left_gripper = std::numeric_limits<double>::quiet_NaN();
};

// After every cycle of either run: the watch, then the caller's observer. True when the run
// must end: the part has left the gripper (there is nothing left to insert).
bool after_cycle(const ControlCycle& c, const Cell& cell, const CellRun::Observer& observe,
                 Watch& w) {
  if (c.skill_started())
    w.peak_force = std::max(w.peak_force, c.skill().bus().wrench.force().norm());
  if (std::isnan(w.left_gripper) && cell.part_left_gripper()) w.left_gripper = c.skill().bus().t;
  if (observe) observe(c, cell);
  return !std::isnan(w.left_gripper);
}

// A run the part's leaving the gripper ended: a failure, whatever the skill was doing.
void add_left_gripper(RunSummary& s, const Watch& w) {
  if (std::isnan(w.left_gripper)) return;
  s.part_left_gripper_s = w.left_gripper;
  s.result = "failure";
  s.reason = fmt::format("the part left the gripper at t = {:.3f} s (it slid out of the jaws)",
                         w.left_gripper);
}

}  // namespace

RunSummary CellRun::run(double max_time, const Observer& observe,
                        const volatile std::sig_atomic_t* stop) {
  Watch watch;
  // Stops at the caller's signal, or once the part has left the gripper.
  volatile std::sig_atomic_t end = stop != nullptr && *stop != 0 ? 1 : 0;
  const LockstepResult r = run_lockstep(
      cycle_, cell_, max_time,
      [&](const ControlCycle& c) {
        if (after_cycle(c, cell_, observe, watch) || (stop != nullptr && *stop != 0)) end = 1;
      },
      &end);
  RunSummary s = summarize(cycle_);  // a supervisor fault ends the run as a failure
  if (r.stopped && std::isnan(watch.left_gripper)) {
    s.result = "failure";
    s.reason = "interrupted";
  }
  add_left_gripper(s, watch);
  add_truth(s, cell_, skill_, r.wall_time, watch.peak_force);
  return s;
}

RunSummary CellRun::run_realtime(RealtimeOptions options, const Observer& observe,
                                 const std::function<void(const RealtimeRunner&)>& ready) {
  if (cycle_.cycles() > 0) throw std::logic_error("CellRun::run_realtime: this cell has run");
  Watch watch;
  const double dt = skill_.definition().control_period;
  const double timeout = options.watchdog_timeout;  // s
  options.observer = [&](const ControlCycle& c) {
    after_cycle(c, cell_, observe, watch);  // a part out of the gripper is reported, not ended
    cell_.advance(dt);
  };
  RealtimeRunner runner(cycle_, cell_, std::move(options));
  if (ready) ready(runner);
  const RealtimeResult r = runner.run();
  RunSummary s = summarize_realtime(cycle_, r, timeout, "the cell");
  add_left_gripper(s, watch);
  add_truth(s, cell_, skill_, r.wall_time, watch.peak_force);
  return s;
}

}  // namespace smp::sim
