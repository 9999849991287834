#pragma once
// One run of a skill in a freshly built simulated cell, from the tare to a final state or the
// time limit: what `smp run` does once and `smp sweep` once per trial. The pieces are built in
// the constructor (setup: may throw) so that a caller can attach a trace to them before run().
#include <csignal>
#include <functional>
#include <memory>

#include "smp/control/cycle.h"
#include "smp/control/realtime_runner.h"
#include "smp/sim/cell.h"
#include "smp/skill/definition.h"
#include "smp/trace/summary.h"

namespace smp::sim {

class CellRun {
 public:
  // @throw std::invalid_argument when the skill's control period is not the world's, or what
  // Cell and SkillMachine throw for a bad world or skill. `models` (may be null): the cell's
  // model from that cache (a sweep's trials share one).
  CellRun(skill::SkillDefinition skill, const WorldConfig& world, ModelCache* models = nullptr);
  CellRun(const CellRun&) = delete;
  CellRun& operator=(const CellRun&) = delete;

  // Called after every cycle, before the physics advances (settling cycles included).
  using Observer = std::function<void(const ControlCycle&, const Cell&)>;

  // Runs in lockstep until the skill finishes, the supervisor (the world's limits) stops it, or max_time (s, simulated, tare included) passes,
  // and summarizes: the skill's result and transitions, the seed, times, ground truth (seated,
  // insertion depth at the end), the fault if any, and the peak |f| of the conditioned wrench while the skill ran.
  // A nonzero *stop (may be null; e.g. set by a signal handler) ends the run at the next cycle
  // boundary: result "failure", reason "interrupted".
  RunSummary run(double max_time, const Observer& observe = {},
                 const volatile std::sig_atomic_t* stop = nullptr);

  // The same run paced in wall-clock time on the real-time runner (control/realtime_runner.h):
  // one cycle per control period on the runner's thread, the physics advanced by one period
  // after each cycle (and after `observe`) on that thread, inside the period: here the
  // simulation stands in for the robot's own servo, and its time is the cycles' (a missed
  // period pauses it too). The runner's watchdog halts the cell. options.max_time (s, wall
  // clock) and options.stop as run()'s; options.observer is replaced. `observe` runs on the
  // cycle's thread and must be real-time safe. `ready` (may be empty) is called once the
  // runner's setup is done, before the first cycle (to print its warnings). The summary has its
  // `realtime` part; a watchdog halt is a failure with reason "watchdog ...".
  // @throw std::invalid_argument for bad options (RealtimeRunner), std::logic_error if this
  // CellRun has run.
  RunSummary run_realtime(RealtimeOptions options, const Observer& observe = {},
                          const std::function<void(const RealtimeRunner&)>& ready = {});

  Cell& cell() noexcept { return cell_; }
  const skill::SkillMachine& skill() const noexcept { return skill_; }
  const ControlCycle& cycle() const noexcept { return cycle_; }

 private:
  Cell cell_;
  skill::SensingChain sensing_;
  skill::SkillMachine skill_;
  ControlCycle cycle_;
};

}  // namespace smp::sim
