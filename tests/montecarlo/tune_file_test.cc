// Tune files: what loads, and each bad input refused at its key with FILE:LINE:COLUMN.
#include "smp/montecarlo/tune_file.h"

#include <gtest/gtest.h>

#include <cmath>

namespace smp::montecarlo {
namespace {

// Beside tests/tune_files/fast_peg.yaml, so that `skill: fast_peg.yaml` resolves.
const std::string kFile = std::string(SMP_SOURCE_DIR) + "/tests/tune_files/inline.yaml";

// Line numbers below count from 1 at `tune:`.
const std::string kGood = R"(tune: fast_peg
skill: fast_peg.yaml
world: fast_peg_world.yaml
search:
  approach_speed: {low: 2 mm/s, high: 40 mm/s, scale: log}
  goal_travel: {low: 11.5 mm, high: 12.5 mm}
training:
  trials: 4
  seed: 100
  max_time: 8 s
  parameters:
    start.position_error.x: {uniform: [-0.02 mm, 0.02 mm]}
held_out: {trials: 8, seed: 5000}
objective: median_time
constraint: {success: 1.0, false_goals: 0}
budget: {evaluations: 25, wall_time: 10 min}
optimizer: {algorithm: cmaes, population: 6, seed: 3, step: 0.25}
)";

// kGood with line `line` (1-based) replaced by `text`.
std::string with_line(int line, const std::string& text) {
  std::string out;
  int n = 1;
  std::size_t start = 0;
  while (start < kGood.size()) {
    const std::size_t end = kGood.find('\n', start);
    out += (n == line ? text : kGood.substr(start, end - start)) + "\n";
    start = end + 1;
    ++n;
  }
  return out;
}

// The one error of a file, without the file's name.
std::string only_error(const std::string& text) {
  const TuneLoad l = load_tune_text(text, kFile);
  EXPECT_FALSE(l.tune.has_value());
  EXPECT_EQ(l.diagnostics.error_count(), 1) << l.diagnostics.text();
  if (l.diagnostics.all().empty()) return "";
  std::string t = l.diagnostics.all().front().text();
  const std::size_t at = t.find(kFile);
  if (at == 0) t = t.substr(kFile.size());
  return t;
}

TEST(TuneFile, LoadsEveryKey) {
  const TuneLoad l = load_tune_text(kGood, kFile);
  ASSERT_TRUE(l.tune) << l.diagnostics.text();
  const TuneDefinition& t = *l.tune;
  EXPECT_EQ(t.name, "fast_peg");
  ASSERT_EQ(t.search.size(), 2u);
  const SearchedParameter& speed = t.search[0];
  EXPECT_EQ(speed.name, "approach_speed");
  EXPECT_DOUBLE_EQ(speed.low, 0.002);
  EXPECT_DOUBLE_EQ(speed.high, 0.040);
  EXPECT_EQ(speed.scale, SearchScale::kLog);
  EXPECT_EQ(speed.unit, "mm/s");
  EXPECT_DOUBLE_EQ(speed.current, 0.020);
  EXPECT_EQ(speed.current_text, "20 mm/s");
  EXPECT_EQ(speed.current_at.line, 16);  // in fast_peg.yaml
  EXPECT_EQ(t.search[1].scale, SearchScale::kLinear);
  EXPECT_EQ(t.training.trials, 4);
  EXPECT_EQ(t.training.seed, 100u);
  EXPECT_DOUBLE_EQ(t.training.max_time, 8.0);
  ASSERT_EQ(t.training.parameters.size(), 1u);
  EXPECT_EQ(t.training.skill, t.skill);
  EXPECT_EQ(t.held_out_trials, 8);
  EXPECT_EQ(t.held_out().seed, 5000u);
  EXPECT_EQ(t.held_out().parameters.size(), 1u);
  EXPECT_EQ(t.objective.time, TimeStatistic::kMedian);
  EXPECT_DOUBLE_EQ(t.constraint.success, 1.0);
  EXPECT_EQ(t.budget.evaluations, 25);
  EXPECT_DOUBLE_EQ(t.budget.wall_time, 600.0);
  EXPECT_EQ(t.optimizer.population, 6);
  EXPECT_EQ(t.optimizer.seed, 3u);
  EXPECT_DOUBLE_EQ(t.optimizer.step, 0.25);
}

TEST(TuneFile, MapsLogAndLinearRangesOntoTheUnitInterval) {
  const TuneLoad l = load_tune_text(kGood, kFile);
  ASSERT_TRUE(l.tune);
  const SearchedParameter& speed = l.tune->search[0];
  EXPECT_DOUBLE_EQ(speed.from_unit(0.0), 0.002);
  EXPECT_NEAR(speed.from_unit(1.0), 0.040, 1e-15);
  EXPECT_NEAR(speed.from_unit(0.5), std::sqrt(0.002 * 0.040), 1e-15);  // the geometric middle
  EXPECT_NEAR(speed.to_unit(speed.from_unit(0.3)), 0.3, 1e-12);
  const SearchedParameter& travel = l.tune->search[1];
  EXPECT_NEAR(travel.from_unit(0.5), 0.012, 1e-15);
}

TEST(TuneFile, ReadsAWeightedObjective) {
  const TuneLoad l =
      load_tune_text(with_line(14, "objective: {time: p95, peak_force_weight: 0.01 s/N}"), kFile);
  ASSERT_TRUE(l.tune) << l.diagnostics.text();
  EXPECT_EQ(l.tune->objective.time, TimeStatistic::kP95);
  EXPECT_DOUBLE_EQ(l.tune->objective.peak_force_weight, 0.01);
}

TEST(TuneFile, RefusesANameTheSkillDoesNotHaveWithTheClosest) {
  EXPECT_EQ(only_error(with_line(5, "  approach_sped: {low: 2 mm/s, high: 40 mm/s}")),
            ":5:3: error: search 'approach_sped': " + std::string(SMP_SOURCE_DIR) +
                "/tests/tune_files/fast_peg.yaml has no parameter 'approach_sped'; did you mean "
                "'approach_speed'?");
}

TEST(TuneFile, RefusesAWorldField) {
  EXPECT_EQ(only_error(with_line(6, "  round_peg.clearance: {low: 0.01 mm, high: 0.1 mm}")),
            ":6:3: error: search 'round_peg.clearance': a world field; only the skill's parameters "
            "are searched (best.yaml is the skill file): draw world fields in "
            "training.parameters");
}

TEST(TuneFile, RefusesARangeThatExcludesTheSkillsOwnValue) {
  EXPECT_EQ(only_error(with_line(5, "  approach_speed: {low: 25 mm/s, high: 40 mm/s}")),
            ":5:3: error: search 'approach_speed': the range 25 mm/s..40 mm/s excludes the "
            "skill's own value 20 mm/s (" +
                std::string(SMP_SOURCE_DIR) +
                "/tests/tune_files/fast_peg.yaml:16:19): the search starts there");
}

TEST(TuneFile, RefusesLowNotBelowHigh) {
  EXPECT_EQ(only_error(with_line(5, "  approach_speed: {low: 40 mm/s, high: 4 mm/s}")),
            ":5:3: error: search 'approach_speed': low (40 mm/s) must be below high (4 mm/s)");
}

TEST(TuneFile, RefusesALogScaleFromZero) {
  EXPECT_EQ(only_error(with_line(5, "  approach_speed: {low: 0 mm/s, high: 40 mm/s, scale: log}")),
            ":5:3: error: search 'approach_speed': a log scale needs low > 0 (low is 0 mm/s)");
}

TEST(TuneFile, RefusesABoundTheSkillRefuses) {
  const std::string e = only_error(with_line(5, "  approach_speed: {low: 2 mm/s, high: 600 mm/s}"));
  EXPECT_EQ(e.rfind(":5:3: error: search 'approach_speed': the skill refuses high = 600 mm/s: ", 0),
            0u)
      << e;
}

TEST(TuneFile, RefusesARangeOfAnotherQuantity) {
  EXPECT_EQ(only_error(with_line(5, "  approach_speed: {low: 2 mm, high: 40 mm}")),
            ":5:3: error: search 'approach_speed': the range is a length, the skill's value "
            "'20 mm/s' a velocity");
}

TEST(TuneFile, RefusesHeldOutSeedsThatOverlapTheTrainingSeeds) {
  EXPECT_EQ(only_error(with_line(13, "held_out: {trials: 8, seed: 97}")),
            ":13:29: error: held_out: seeds 97..104 overlap the training seeds 100..103: the "
            "held-out trials must be ones the search never saw");
}

TEST(TuneFile, RefusesSeedRangesThatWrapPastTheLastSeed) {
  // 4 held-out trials from 2^64 - 2 would run seeds 2^64 - 2, 2^64 - 1, 0, 1: it printed
  // "seeds 18446744073709551614..1" and ran.
  EXPECT_EQ(only_error(with_line(13, "held_out: {trials: 4, seed: 18446744073709551614}")),
            ":13:29: error: held_out: 4 trials from seed 18446744073709551614 pass the last seed, "
            "2^64 - 1, and wrap onto seeds 0, 1, ... (the training seeds 100..103)");
  // Training from 2^64 - 1 wraps onto seed 0, 1, 2 (and the held-out seed 0).
  const std::string training = with_line(9, "  seed: 18446744073709551615");
  std::string text = training;
  text.replace(text.find("seed: 5000"), 10, "seed: 0");
  EXPECT_EQ(only_error(text),
            ":9:9: error: training: 4 trials from seed 18446744073709551615 pass the last seed, "
            "2^64 - 1, and wrap onto seeds 0, 1, ...");
  // The last 4 seeds, 2^64 - 4 .. 2^64 - 1, are a range like any other.
  const TuneLoad last = load_tune_text(with_line(9, "  seed: 18446744073709551612"), kFile);
  EXPECT_TRUE(last.tune) << last.diagnostics.text();
}

TEST(TuneFile, RefusesUnknownKeysWithTheClosest) {
  const std::string top = only_error(with_line(16, "budgt: {evaluations: 25}"));
  EXPECT_EQ(top.rfind(":16:1: error: ", 0), 0u) << top;
  EXPECT_NE(top.find("'budget'"), std::string::npos) << top;
  const std::string inner =
      only_error(with_line(5, "  approach_speed: {low: 2 mm/s, high: 40 mm/s, scal: log}"));
  EXPECT_EQ(inner.rfind(":5:48: error: ", 0), 0u) << inner;
  EXPECT_NE(inner.find("'scale'"), std::string::npos) << inner;
}

TEST(TuneFile, RefusesAnUnknownObjective) {
  EXPECT_EQ(only_error(with_line(14, "objective: mean_time")),
            ":14:12: error: objective: 'mean_time' is not one of 'median_time' or 'p95_time', or "
            "{time: median, peak_force_weight: 0.01 s/N}; did you mean 'median_time'?");
}

TEST(TuneFile, RefusesAParameterBothSearchedAndDrawn) {
  EXPECT_EQ(only_error(with_line(12, "    approach_speed: 5 mm/s")),
            ":5:3: error: search 'approach_speed': also drawn in training.parameters: a "
            "parameter is either searched or drawn");
}

TEST(TuneFile, RefusesABudgetSmallerThanOneGeneration) {
  EXPECT_EQ(only_error(with_line(16, "budget: {evaluations: 6}")),
            ":16:23: error: budget.evaluations: 6 is fewer than the start and one generation of "
            "the population's 6 (at least 7)");
}

TEST(TuneFile, ABudgetPastTheLargestWholeNumberSaysSo) {
  // It said "expected a whole number" of 1000000000000.
  EXPECT_EQ(only_error(with_line(16, "budget: {evaluations: 1000000000000}")),
            ":16:23: error: budget.evaluations: 1000000000000 is too large a whole number (at "
            "most 2147483647)");
}

TEST(TuneFile, RefusesAHeldOutSetWithoutItsOwnSeed) {
  EXPECT_EQ(only_error(with_line(13, "held_out: {trials: 8}")),
            ":13:1: error: held_out: missing 'seed: S' (seeds disjoint from the training's)");
}

TEST(TuneFile, RefusesAMissingHeldOutSet) {
  EXPECT_EQ(only_error(with_line(13, "")), ": error: missing 'held_out: {trials: N, seed: S}'");
}

}  // namespace
}  // namespace smp::montecarlo

namespace smp::montecarlo {
namespace {

// Every prefix of the good file, and each line replaced by a scalar, a list or a mapping:
// each loads or is refused with a message, never an exception (the fuzzer's rule).
TEST(TuneFile, RefusesMangledFilesWithAMessageNeverAnException) {
  std::vector<std::string> texts;
  for (std::size_t n = 0; n < kGood.size(); n += 7) texts.push_back(kGood.substr(0, n));
  for (int line = 1; line <= 17; ++line)
    for (const char* junk : {"x", "- 1", "[", "a: {b: [c]}", "search: 3", "training: [1]",
                             "held_out: {trials: -1, seed: x}", "skill: /dev/zero"})
      texts.push_back(with_line(line, junk));
  for (const std::string& text : texts) {
    TuneLoad l;
    EXPECT_NO_THROW(l = load_tune_text(text, kFile)) << text;
    EXPECT_TRUE(l.tune.has_value() || l.diagnostics.has_errors()) << text;
  }
}

// n trials that all succeed show n / (n + 1.96^2) at the low end of their 95 % Wilson interval.
TEST(TuneFile, TheTrialsThatCanShowASuccessRateAreTheWilsonBoundsClosedForm) {
  const double z2 = 1.959963984540054 * 1.959963984540054;
  for (const double c : {0.5, 0.9, 0.95, 0.99, 0.999}) {
    const std::optional<std::size_t> n = trials_to_show(c);
    ASSERT_TRUE(n) << c;
    EXPECT_EQ(*n, static_cast<std::size_t>(std::ceil(c * z2 / (1.0 - c) - 1e-9))) << c;
  }
  EXPECT_EQ(trials_to_show(0.99), 381u);
  EXPECT_EQ(trials_to_show(0.95), 73u);
  EXPECT_FALSE(trials_to_show(1.0));  // no number of trials shows it
  EXPECT_FALSE(trials_to_show(0.9999999));  // 38 million: past kMaxTrials
  EXPECT_EQ(trials_to_show(0.0), 1u);
}

TEST(TuneFile, WarnsOfTrialsTooFewForTheConstraintAndSaysHowManyWould) {
  const TuneLoad l = load_tune_text(
      with_line(13, "held_out: {trials: 400, seed: 5000}") + "",
      kFile);
  ASSERT_TRUE(l.tune) << l.diagnostics.text();
  TuneDefinition t = *l.tune;
  t.constraint.success = 0.99;
  t.training.trials = 6;
  const std::vector<std::string> w = trial_count_warnings(t);
  ASSERT_EQ(w.size(), 1u);  // 400 held-out trials can show 99 %; 6 training trials cannot
  EXPECT_NE(w[0].find("training: the 6 trials cannot show success >= 0.99"), std::string::npos)
      << w[0];
  EXPECT_NE(w[0].find("381 would show it"), std::string::npos) << w[0];
  t.training.trials = 381;
  EXPECT_TRUE(trial_count_warnings(t).empty());
  t.constraint.success = 1.0;
  ASSERT_EQ(trial_count_warnings(t).size(), 2u);
  EXPECT_NE(trial_count_warnings(t)[1].find("no number of trials shows a success of 1"),
            std::string::npos);
}

}  // namespace
}  // namespace smp::montecarlo
