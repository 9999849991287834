#include "smp/montecarlo/tune_candidate.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace smp::montecarlo {

std::vector<double> CandidateScore::measures() const {
  return {double(trials), double(successes), double(false_goals), double(errors),      median_time,
          p95_time,       peak_force,        objective,           feasible ? 1.0 : 0.0};
}

CandidateScore CandidateScore::from(const std::vector<double>& m, double fitness) {
  if (m.size() != 9) throw std::invalid_argument("a candidate's record has not 9 measures");
  CandidateScore s;
  s.trials = static_cast<std::size_t>(m[0]);
  s.successes = static_cast<std::size_t>(m[1]);
  s.false_goals = static_cast<std::size_t>(m[2]);
  s.errors = static_cast<std::size_t>(m[3]);
  s.median_time = m[4];
  s.p95_time = m[5];
  s.peak_force = m[6];
  s.objective = m[7];
  s.feasible = m[8] != 0.0;
  s.fitness = fitness;
  return s;
}

std::vector<double> si_values(const TuneDefinition& tune, const std::vector<double>& x) {
  std::vector<double> si;
  for (std::size_t j = 0; j < tune.search.size(); ++j) si.push_back(tune.search[j].from_unit(x[j]));
  return si;
}

std::vector<double> unit_vector(const TuneDefinition& tune, const std::vector<double>& si) {
  std::vector<double> x;
  for (std::size_t j = 0; j < tune.search.size(); ++j) x.push_back(tune.search[j].to_unit(si[j]));
  return x;
}

SweepDefinition candidate_sweep(const TuneDefinition& tune, const SweepDefinition& base,
                                const std::vector<double>& si) {
  SweepDefinition s = base;
  for (std::size_t j = 0; j < tune.search.size(); ++j) {
    const SearchedParameter& p = tune.search[j];
    SweptParameter fixed;
    fixed.name = p.name;
    fixed.where = p.where;
    fixed.distribution.kind = DistributionKind::kFixed;
    fixed.distribution.values = {fmt::format("{:.17g}", si[j])};
    fixed.distribution.numbers = {si[j]};
    fixed.distribution.unit = p.unit;
    fixed.distribution.unit_scale = p.unit_scale;
    s.parameters.push_back(std::move(fixed));
  }
  return s;
}

CandidateScore score(const TuneDefinition& tune, const std::vector<TrialResult>& results,
                     double max_time) {
  CandidateScore c;
  const double w = tune.objective.peak_force_weight;
  std::vector<double> times, costs;
  for (const TrialResult& r : results) {
    ++c.trials;
    const GoalOutcome o = goal_outcome(r);
    const bool success = o == GoalOutcome::kTruePositive;
    if (success) ++c.successes;
    if (o == GoalOutcome::kFalsePositive) ++c.false_goals;
    if (!r.error.empty()) ++c.errors;
    const double t = success
                         ? std::min(r.summary.goal_time_s.value_or(r.summary.sim_time_s), max_time)
                         : max_time;
    const double f = r.error.empty() ? r.summary.peak_force_n : 0.0;
    c.peak_force = std::max(c.peak_force, f);
    times.push_back(t);
    costs.push_back(t + w * std::min(f, kObjectiveForceCap));
  }
  const double q = tune.objective.time == TimeStatistic::kMedian ? 0.5 : 0.95;
  c.median_time = quantile(times, 0.5);
  c.p95_time = quantile(times, 0.95);
  c.objective = quantile(costs, q);
  const double allowed = tune.constraint.false_goals;
  const double n = std::max<double>(1.0, double(c.trials));
  const double shortfall = std::max(0.0, tune.constraint.success - c.success_rate()) +
                           std::max(0.0, double(c.false_goals) - allowed) / n;
  c.feasible = c.trials > 0 && c.success_rate() >= tune.constraint.success &&
               double(c.false_goals) <= allowed;
  c.fitness = c.feasible ? c.objective
                         : (max_time + w * kObjectiveForceCap) * (1.0 + std::max(shortfall, 1e-9));
  return c;
}

}  // namespace smp::montecarlo
