#pragma once
// One candidate of a tune (docs/tuning.md): the training sweep with the searched parameters
// fixed at the candidate's values, so that every candidate runs on the same trials (common
// random numbers), and its score. A trial succeeds when its skill declared the goal and the
// part is seated (a goal with the part not seated is a false goal); its time is the goal's
// time, max_time for a trial that did not succeed. Setup-time code.
#include <cstddef>
#include <vector>

#include "smp/montecarlo/sweep_report.h"
#include "smp/montecarlo/tune_file.h"

namespace smp::montecarlo {

// A peak force above this counts as this in the objective (N): no cell's sensor reads past it,
// and it bounds every feasible objective below the infeasible penalty's base.
inline constexpr double kObjectiveForceCap = 1e4;

struct CandidateScore {
  std::size_t trials = 0, successes = 0, false_goals = 0, errors = 0;
  double median_time = 0.0, p95_time = 0.0;  // s, failures at max_time
  double peak_force = 0.0;                   // N, the largest over the trials
  double objective = 0.0;  // the objective's statistic of time + weight * peak force, s
  bool feasible = false;   // the constraint holds
  double fitness = 0.0;    // objective when feasible, else the penalty (always larger)

  double success_rate() const { return trials ? double(successes) / double(trials) : 0.0; }
  std::vector<double> measures() const;  // for the search's record and its cache
  static CandidateScore from(const std::vector<double>& measures, double fitness);
};

// The searched parameters' SI values of a unit vector (the tune's search order), and back.
std::vector<double> si_values(const TuneDefinition& tune, const std::vector<double>& x);
std::vector<double> unit_vector(const TuneDefinition& tune, const std::vector<double>& si);

// The sweep of a candidate: `base` (the training or held-out sweep) with each searched
// parameter added as a fixed value (its SI number in full precision), after the drawn ones so
// that their draws are unchanged.
SweepDefinition candidate_sweep(const TuneDefinition& tune, const SweepDefinition& base,
                                const std::vector<double>& si);

// The score of a candidate's trials. Infeasible: fitness = (max_time + weight * cap) *
// (1 + shortfall), the shortfall being how far the success rate is below the constraint's plus
// the false goals over the allowed, per trial: larger than any feasible objective, and smaller
// the nearer the constraint.
CandidateScore score(const TuneDefinition& tune, const std::vector<TrialResult>& results,
                     double max_time);

}  // namespace smp::montecarlo
