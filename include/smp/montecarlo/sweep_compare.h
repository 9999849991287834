#pragma once
// Two runs of the same trials compared (`smp sweep compare`): one sweep's trials, on the same
// seeds with the same drawn values, run where one thing differs (the physics timestep, a build,
// a version of the skill), row by row of their results.csv. What is asked of them: do the
// success rates differ (McNemar's exact test on the trials' paired outcomes), do the goal times
// and the peak forces come from one distribution (two-sample Kolmogorov-Smirnov), how many
// trials ended the same way. Reporting only: strings and allocation are fine here.
#include <cstddef>
#include <string>
#include <vector>

#include "smp/montecarlo/results_table.h"
#include "smp/montecarlo/statistics.h"

namespace smp::montecarlo {

// One run's figures, over the trials both runs hold.
struct ComparedRun {
  std::string name;  // as given (its output folder)
  std::size_t successes = 0;
  Interval success;             // Wilson 95 %
  std::size_t false_goals = 0;  // goal declared with the part not seated (goal column fp)
  std::size_t errors = 0;       // trials that could not run
  double goal_time_median = 0.0, goal_time_p95 = 0.0;    // s, of the trials with a goal (NaN: none)
  double peak_force_median = 0.0, peak_force_max = 0.0;  // N, every trial that ran
};

struct SweepComparison {
  ComparedRun reference, other;
  std::size_t trials = 0;        // in both, matched by trial and seed
  std::size_t same_outcome = 0;  // the same result and final state in both
  std::size_t only_reference_succeeded = 0, only_other_succeeded = 0;
  double success_p = 1.0;    // McNemar's exact test on those two counts
  TwoSampleTest goal_time;   // the goal times of the trials with a goal, s
  TwoSampleTest peak_force;  // the peak forces, N
  // s: the 95th percentile of |goal time difference| over the trials with a goal in both
  double goal_time_difference_p95 = 0.0;
  // The drawn-value columns whose cell differs in some trial (or that only one table has):
  // what the two runs were run with differently (e.g. physics.timestep).
  std::vector<std::string> differing_columns;

  // No test tells the runs apart at `alpha`: success, goal times and peak forces alike.
  bool indistinguishable(double alpha = 0.05) const;
};

// @throw std::runtime_error "NAME: ..." when a table lacks a column results.csv has, or the two
// hold other trials, or a trial's seed differs between them (they are not runs of the same
// trials).
SweepComparison compare_runs(const ResultsTable& reference, const std::string& reference_name,
                             const ResultsTable& other, const std::string& other_name);

// A Markdown table, a row per run: the reference first, then each comparison's other run with
// its tests against the reference.
std::string comparison_markdown(const std::vector<SweepComparison>& comparisons);

}  // namespace smp::montecarlo
