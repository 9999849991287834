#include "smp/montecarlo/cmaes_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

namespace smp::montecarlo {
namespace {

// The unit box, its fitness the driver's (pagmo copies a problem: this holds a pointer).
struct UnitBoxProblem {
  std::size_t dimensions = 1;
  const std::function<double(const pagmo::vector_double&)>* fitness_of = nullptr;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {(*fitness_of)(x)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimensions, 0.0), pagmo::vector_double(dimensions, 1.0)};
  }
};

// CMA-ES's own stop on the spread of its samples, in unit coordinates.
constexpr double kXTolerance = 1e-6;

}  // namespace

std::string vector_key(const std::vector<double>& x) {
  std::string key;
  for (std::size_t i = 0; i < x.size(); ++i) key += fmt::format("{}{:a}", i ? ";" : "", x[i]);
  return key;
}

std::string_view search_end_text(SearchEnd e) noexcept {
  switch (e) {
    case SearchEnd::kEvaluations: return "the evaluation budget is spent";
    case SearchEnd::kWallTime: return "the wall-time budget is spent";
    case SearchEnd::kConverged: return "CMA-ES converged (its step fell below 1e-6)";
    case SearchEnd::kStopped: return "stopped";
  }
  return "?";
}

SearchResult cmaes_search(const SearchSettings& s, const SearchCallbacks& callbacks,
                          const EvaluationCache& cache) {
  if (s.start.empty()) throw std::invalid_argument("cmaes_search: no dimension to search");
  if (s.population < 5) throw std::invalid_argument("cmaes_search: a population below 5");
  if (!(s.step > 0.0)) throw std::invalid_argument("cmaes_search: a step <= 0");
  if (!callbacks.evaluate) throw std::invalid_argument("cmaes_search: no evaluation function");
  const auto started = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };

  SearchResult result;
  std::map<std::string, std::size_t> seen;  // vector_key -> index into result.evaluations
  int generation = 0, index = 0;
  const std::function<double(const pagmo::vector_double&)> fitness_of =
      [&](const pagmo::vector_double& x) {
        const int i = index++;
        const std::string key = vector_key(x);
        if (const auto it = seen.find(key); it != seen.end())
          return result.evaluations[it->second].result.fitness;
        EvaluationRecord r;
        r.generation = generation;
        r.index = i;
        r.x = x;
        if (const auto hit = cache.find(key); hit != cache.end()) {
          r.result = hit->second;
          r.from_cache = true;
        } else {
          r.result = callbacks.evaluate(x);  // SearchStopped passes through: not recorded
        }
        seen.emplace(key, result.evaluations.size());
        result.evaluations.push_back(std::move(r));
        const EvaluationRecord& back = result.evaluations.back();
        if (back.result.fitness < result.evaluations[result.best].result.fitness)
          result.best = result.evaluations.size() - 1;
        if (callbacks.on_evaluation) callbacks.on_evaluation(back);
        return back.result.fitness;
      };
  const auto report = [&] {
    if (callbacks.on_generation)
      callbacks.on_generation({generation, result.evaluations.size(), result.best, wall()});
  };

  UnitBoxProblem udp;
  udp.dimensions = s.start.size();
  udp.fitness_of = &fitness_of;
  const pagmo::problem problem{udp};
  // memory: the adapted mean, step and covariance carry over from one evolve() to the next, so
  // that one generation at a time is the same search as all at once. ftol 0: a generation whose
  // candidates all score the same (all infeasible by as much) does not end the search.
  const pagmo::cmaes cmaes(1u, -1, -1, -1, -1, s.step, 0.0, kXTolerance, true, true, s.seed);
  try {
    // The start: the population is the start vector repeated (one evaluation), so that CMA-ES's
    // first mean (its population's best) is the skill's own values.
    pagmo::population population{problem, 0u, s.seed};
    for (int k = 0; k < s.population; ++k) population.push_back(s.start);
    report();
    for (;;) {
      const std::size_t used = result.evaluations.size();
      if (used + static_cast<std::size_t>(s.population) >
          static_cast<std::size_t>(s.max_evaluations)) {
        result.end = SearchEnd::kEvaluations;
        break;
      }
      if (wall() >= s.max_wall_s) {
        result.end = SearchEnd::kWallTime;
        break;
      }
      if (callbacks.stop && callbacks.stop()) {
        result.end = SearchEnd::kStopped;
        break;
      }
      ++generation;
      index = 0;
      population = cmaes.evolve(population);
      if (index == 0) {  // it asked for no candidate: its step is below the tolerance
        --generation;
        result.end = SearchEnd::kConverged;
        break;
      }
      result.generations = generation;
      report();
    }
  } catch (const SearchStopped&) {
    result.end = SearchEnd::kStopped;
  }
  return result;
}

}  // namespace smp::montecarlo
