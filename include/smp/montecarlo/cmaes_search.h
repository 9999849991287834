#pragma once
// A minimisation over the unit box [0, 1]^n by pagmo2's CMA-ES (Hansen's covariance matrix
// adaptation, bounds enforced), driven one generation at a time, behind one evaluation
// function. What `smp tune` searches with; any function of a unit vector can be searched the
// same way (the tests search a quadratic with a known minimum). Every evaluation is recorded;
// a vector seen before is not evaluated again, and a cache (the evaluations of an earlier,
// stopped run of the same search: same start, population, seed and step) answers the vectors
// it holds, so that the same search resumed reaches exactly what it would have reached.
// Setup-time code: strings, allocation and exceptions are fine here.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace smp::montecarlo {

// What the search knows of one evaluated vector, and what it records of it.
struct Evaluation {
  double fitness = 0.0;  // minimised
  // Whatever else the caller measured (reported, not used by the search), e.g. the
  // candidate's success and times; the cache keeps it.
  std::vector<double> measures;
};

struct EvaluationRecord {
  int generation = 0;     // 0: the start; then 1, 2, ...
  int index = 0;          // its place in its generation's population
  std::vector<double> x;  // the unit vector
  Evaluation result;
  bool from_cache = false;  // answered by the cache, not evaluated in this run
};

// The exact key of a vector: its components in hex-float text ("0x1.8p-1"), ';'-separated.
std::string vector_key(const std::vector<double>& x);

using EvaluationCache = std::map<std::string, Evaluation>;  // by vector_key

// Thrown by an evaluation function to stop the search (Ctrl-C): that evaluation is not recorded.
class SearchStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SearchSettings {
  std::vector<double> start;  // in [0, 1]^n, n >= 1: the first candidate (the mean's start)
  int population = 8;         // candidates per generation, >= 5
  std::uint32_t seed = 1;     // CMA-ES's random stream
  double step = 0.3;          // initial step size in unit coordinates
  int max_evaluations = 200;  // a generation starts only if it fits in what is left
  double max_wall_s = std::numeric_limits<double>::infinity();  // checked between generations
};

enum class SearchEnd {
  kEvaluations,  // the next generation would pass max_evaluations
  kWallTime,     // max_wall_s passed
  kConverged,    // CMA-ES's step fell below its tolerance: no new candidate
  kStopped,      // the evaluation function threw SearchStopped, or stop() said so
};
std::string_view search_end_text(SearchEnd e) noexcept;

struct GenerationReport {
  int generation = 0;
  std::size_t evaluations = 0;  // recorded so far
  std::size_t best = 0;         // index of the best record so far (lowest fitness, first)
  double wall_s = 0.0;          // since the search started
};

struct SearchCallbacks {
  std::function<Evaluation(const std::vector<double>& x)> evaluate;  // required
  std::function<void(const EvaluationRecord&)> on_evaluation;        // after each record
  std::function<void(const GenerationReport&)> on_generation;        // after each generation
  std::function<bool()> stop;  // asked between generations: true ends the search
};

struct SearchResult {
  std::vector<EvaluationRecord> evaluations;  // in the order they were made
  std::size_t best = 0;                       // index into evaluations
  int generations = 0;                        // completed after the start
  SearchEnd end = SearchEnd::kEvaluations;
};

// Minimises over [0, 1]^n. @throw std::invalid_argument for bad settings.
SearchResult cmaes_search(const SearchSettings& settings, const SearchCallbacks& callbacks,
                          const EvaluationCache& cache = {});

}  // namespace smp::montecarlo
