#pragma once
// What a sweep writes (docs/sweeps.md): results.csv (one row per trial), summary.json (the
// success rate with its 95 % Wilson interval, the goal detection's confusion counts against the
// simulator's ground truth, insertion times and peak forces) and one PNG per swept parameter,
// success rate against it. Reporting only: strings and allocation are fine here.
#include <string>
#include <vector>

#include "smp/montecarlo/sampling.h"
#include "smp/montecarlo/statistics.h"
#include "smp/montecarlo/sweep_file.h"
#include "smp/report/skill_graph.h"
#include "smp/trace/summary.h"

namespace smp::montecarlo {

struct TrialResult {
  TrialValues values;
  RunSummary summary;
  std::string error;  // non-empty: the trial could not run (what was thrown); a failure
};

// The goal detection against ground truth (trace/summary.h); a trial that could not run, or ran
// without ground truth, is a negative that is not seated.
GoalOutcome goal_outcome(const TrialResult& r);

// Success against one parameter: a grid's values in file order; a uniform or normal draw in
// up to max_bins bins of equal counts (at least 10 trials each), ordered by value.
struct SuccessBin {
  double low = 0.0, high = 0.0;  // the bin's value range, in the parameter's unit
  double centre = 0.0;           // the median value in the bin, same unit (NaN: not a number)
  std::string label;             // the value as written (grid), or "low..high"
  std::size_t trials = 0, successes = 0;
  Interval wilson;
};
std::vector<SuccessBin> success_by_parameter(const SweepDefinition& sweep,
                                             const std::vector<TrialResult>& results,
                                             std::size_t parameter, std::size_t max_bins = 8);

// The counts and times a sweep reports, over its results.
struct SweepTally {
  std::size_t trials = 0, successes = 0, errors = 0;
  std::size_t outcomes[4] = {0, 0, 0, 0};  // by GoalOutcome
  std::vector<double> goal_times;          // s, the successful trials' goal times
  std::vector<double> peak_forces;         // N, the trials that ran
  std::size_t count(GoalOutcome o) const { return outcomes[static_cast<int>(o)]; }
};
SweepTally tally(const std::vector<TrialResult>& results);

// How many trials took each of the skill's transitions (report/skill_graph.h): a transition a
// trial took twice (a retry) counts once for it.
report::TransitionCounts transition_counts(const std::vector<TrialResult>& results);

struct SweepTiming {
  double wall_time_s = 0.0;
  int jobs = 1;
};

// One row per trial, trial order; the same bytes whatever -j was (no wall times in it). Its last
// column, `rerun`, is the `smp run` command line that runs the trial again (rerun_command,
// trace/trace_header.h) with `world_path` (empty: the sweep's world, else none: the skill's).
std::string results_csv(const SweepDefinition& sweep, const std::vector<TrialResult>& results,
                        const std::string& world_path = "");

// The `smp run` command line of one trial: the sweep's skill, the world, the trial's seed, every
// value the sweep's parameters drew for it as a --set (drawn numbers in 17 digits: exact), the
// sweep's time limit.
std::string trial_rerun_command(const SweepDefinition& sweep, const TrialValues& values,
                                const std::string& world_path);
// `ursim_robot`: the robot file the trials ran with over UR's protocols (`smp sweep --ursim`),
// recorded as "ursim_robot"; empty: they ran in the cell, lockstep ("ursim_robot": null).
// Last, "sensitivity_measure" and "sensitivity": what the outcome depends on
// (sweep_sensitivity.h).
std::string summary_json(const SweepDefinition& sweep, const std::vector<TrialResult>& results,
                         const SweepTiming& timing, const std::string& ursim_robot = "");
// success_vs_<parameter>.png (and its .dat) for every parameter that is not fixed, into out_dir.
// Returns the PNGs written. @throw GnuplotError, std::runtime_error for an unwritable folder.
std::vector<std::string> write_success_plots(const SweepDefinition& sweep,
                                             const std::vector<TrialResult>& results,
                                             const std::string& out_dir,
                                             const std::string& gnuplot = "gnuplot");

}  // namespace smp::montecarlo
