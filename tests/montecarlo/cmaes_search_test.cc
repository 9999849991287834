// The CMA-ES driver of `smp tune` on functions with a closed-form minimum, its determinism, its
// budget and its resume: a search answered from a stopped search's records reaches exactly
// what the uninterrupted one reaches.
#include "smp/montecarlo/cmaes_search.h"

#include <gtest/gtest.h>

#include <cmath>

namespace smp::montecarlo {
namespace {

// A shifted quadratic in unit coordinates: minimum 0 at `centre`.
Evaluation quadratic(const std::vector<double>& x, const std::vector<double>& centre) {
  double f = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) f += (x[i] - centre[i]) * (x[i] - centre[i]);
  return {f, {f * 2.0}};
}

// Rosenbrock's valley mapped onto the unit box: x in [0, 1] is 4x - 2 in [-2, 2]; the minimum
// 0 at (1, 1), i.e. x = (0.75, 0.75).
Evaluation rosenbrock(const std::vector<double>& x) {
  const double a = 4.0 * x[0] - 2.0, b = 4.0 * x[1] - 2.0;
  const double f = (1.0 - a) * (1.0 - a) + 100.0 * (b - a * a) * (b - a * a);
  return {f, {}};
}

SearchSettings settings(std::vector<double> start, int evaluations) {
  SearchSettings s;
  s.start = std::move(start);
  s.population = 8;
  s.seed = 7;
  s.step = 0.3;
  s.max_evaluations = evaluations;
  return s;
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d);
}

TEST(CmaesSearch, FindsAShiftedQuadraticsMinimumOnASmallBudget) {
  const std::vector<double> centre{0.3, 0.7, 0.55};
  SearchCallbacks c;
  c.evaluate = [&](const std::vector<double>& x) { return quadratic(x, centre); };
  const SearchResult r = cmaes_search(settings({0.5, 0.5, 0.5}, 400), c);
  ASSERT_FALSE(r.evaluations.empty());
  const EvaluationRecord& best = r.evaluations[r.best];
  EXPECT_LT(distance(best.x, centre), 0.01) << "best fitness " << best.result.fitness;
  EXPECT_LE(r.evaluations.size(), 400u);
  EXPECT_EQ(r.end, SearchEnd::kEvaluations);
  // The start is the first record, evaluated once for the whole first population.
  EXPECT_EQ(r.evaluations.front().x, (std::vector<double>{0.5, 0.5, 0.5}));
  EXPECT_EQ(r.evaluations.front().generation, 0);
  EXPECT_EQ(r.evaluations[1].generation, 1);
  EXPECT_EQ(r.evaluations.front().result.measures, quadratic({0.5, 0.5, 0.5}, centre).measures);
}

TEST(CmaesSearch, FindsRosenbrocksMinimumInUnitCoordinates) {
  SearchCallbacks c;
  c.evaluate = rosenbrock;
  const SearchResult r = cmaes_search(settings({0.5, 0.5}, 1200), c);
  const EvaluationRecord& best = r.evaluations[r.best];
  EXPECT_LT(distance(best.x, {0.75, 0.75}), 0.01) << "best fitness " << best.result.fitness;
}

TEST(CmaesSearch, KeepsEveryCandidateInTheBoxAndReachesAMinimumOnItsEdge) {
  const std::vector<double> centre{1.3, -0.2};  // outside: the minimum in the box is (1, 0)
  SearchCallbacks c;
  bool inside = true;
  c.evaluate = [&](const std::vector<double>& x) {
    for (const double v : x) inside = inside && v >= 0.0 && v <= 1.0;
    return quadratic(x, centre);
  };
  const SearchResult r = cmaes_search(settings({0.5, 0.5}, 200), c);
  EXPECT_TRUE(inside);
  EXPECT_LT(distance(r.evaluations[r.best].x, {1.0, 0.0}), 1e-3);
}

TEST(CmaesSearch, IsTheSameSearchForTheSameSeedAndAnotherForAnother) {
  const std::vector<double> centre{0.2, 0.4};
  SearchCallbacks c;
  c.evaluate = [&](const std::vector<double>& x) { return quadratic(x, centre); };
  const SearchResult a = cmaes_search(settings({0.5, 0.5}, 60), c);
  const SearchResult b = cmaes_search(settings({0.5, 0.5}, 60), c);
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  for (std::size_t i = 0; i < a.evaluations.size(); ++i)
    EXPECT_EQ(a.evaluations[i].x, b.evaluations[i].x) << i;
  SearchSettings other = settings({0.5, 0.5}, 60);
  other.seed = 8;
  const SearchResult d = cmaes_search(other, c);
  EXPECT_NE(a.evaluations[1].x, d.evaluations[1].x);
}

TEST(CmaesSearch, StartsAGenerationOnlyWhenItFitsTheBudget) {
  SearchCallbacks c;
  c.evaluate = [](const std::vector<double>& x) { return quadratic(x, {0.4, 0.6}); };
  std::vector<int> generations;
  c.on_generation = [&](const GenerationReport& g) { generations.push_back(g.generation); };
  // 1 (the start) + 8 per generation: 3 generations fit in 30, a 4th would need 33.
  const SearchResult r = cmaes_search(settings({0.5, 0.5}, 30), c);
  EXPECT_EQ(r.generations, 3);
  EXPECT_EQ(r.evaluations.size(), 25u);
  EXPECT_EQ(generations, (std::vector<int>{0, 1, 2, 3}));
}

// The records of a search stopped after `generations` generations, or inside the next one
// after `evaluations` of its evaluations.
SearchResult stopped_search(const SearchSettings& s, const std::vector<double>& centre,
                            int generations, int evaluations) {
  SearchCallbacks c;
  int done = 0, generation = 0;
  c.evaluate = [&](const std::vector<double>& x) {
    if (generation >= generations && done >= evaluations) throw SearchStopped("stop");
    if (generation >= generations) ++done;
    return quadratic(x, centre);
  };
  c.on_generation = [&](const GenerationReport& g) { generation = g.generation; };
  return cmaes_search(s, c);
}

TEST(CmaesSearch, ResumedFromAStoppedSearchsRecordsReachesTheUninterruptedResult) {
  const std::vector<double> centre{0.35, 0.8, 0.1};
  const SearchSettings s = settings({0.5, 0.5, 0.5}, 120);
  SearchCallbacks whole;
  whole.evaluate = [&](const std::vector<double>& x) { return quadratic(x, centre); };
  const SearchResult uninterrupted = cmaes_search(s, whole);

  for (const int inside : {0, 3}) {  // stopped between generations, and inside one
    const SearchResult first = stopped_search(s, centre, 4, inside);
    EXPECT_EQ(first.end, SearchEnd::kStopped);
    EXPECT_EQ(first.evaluations.size(), 1u + 4u * 8u + static_cast<std::size_t>(inside));
    EvaluationCache cache;
    for (const EvaluationRecord& r : first.evaluations) cache[vector_key(r.x)] = r.result;

    SearchCallbacks again;
    std::size_t evaluated = 0;
    again.evaluate = [&](const std::vector<double>& x) {
      ++evaluated;
      return quadratic(x, centre);
    };
    const SearchResult resumed = cmaes_search(s, again, cache);
    ASSERT_EQ(resumed.evaluations.size(), uninterrupted.evaluations.size()) << inside;
    for (std::size_t i = 0; i < resumed.evaluations.size(); ++i) {
      EXPECT_EQ(resumed.evaluations[i].x, uninterrupted.evaluations[i].x) << i;
      EXPECT_EQ(resumed.evaluations[i].result.fitness, uninterrupted.evaluations[i].result.fitness);
      EXPECT_EQ(resumed.evaluations[i].from_cache, i < first.evaluations.size()) << i;
    }
    EXPECT_EQ(resumed.best, uninterrupted.best);
    EXPECT_EQ(evaluated, uninterrupted.evaluations.size() - first.evaluations.size());
  }
}

TEST(CmaesSearch, KeysVectorsExactly) {
  const double a = 0.3, b = std::nextafter(0.3, 1.0);
  EXPECT_NE(vector_key({a, 0.5}), vector_key({b, 0.5}));
  EXPECT_EQ(vector_key({0.75, 0.5}), "0x1.8p-1;0x1p-1");
}

TEST(CmaesSearch, RefusesSettingsItCannotSearchWith) {
  SearchCallbacks c;
  c.evaluate = [](const std::vector<double>& x) { return quadratic(x, {0.1}); };
  SearchSettings s = settings({0.5}, 50);
  s.population = 4;
  EXPECT_THROW(cmaes_search(s, c), std::invalid_argument);
  EXPECT_THROW(cmaes_search(settings({}, 50), c), std::invalid_argument);
}

}  // namespace
}  // namespace smp::montecarlo
