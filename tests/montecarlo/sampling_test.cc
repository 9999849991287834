#include "smp/montecarlo/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace smp::montecarlo {
namespace {

SweepDefinition sweep_of(const std::string& parameters, int trials = 2000) {
  const SweepLoad l = load_sweep_text(
      "sweep: s\nskill: k.yaml\ntrials: " + std::to_string(trials) + "\nseed: 7\nparameters:\n" + parameters,
      "s.yaml");
  EXPECT_TRUE(l.sweep) << l.diagnostics.text();
  return *l.sweep;
}

TEST(Sampling, DrawsHaveTheDistributionsMoments) {
  const SweepDefinition s = sweep_of("  u: {uniform: [-1 mm, 3 mm]}\n  n: {normal: {mean: 2 N, std: 0.5 N}}\n", 20000);
  double su = 0, su2 = 0, sn = 0, sn2 = 0, lo = 1, hi = -1;
  const double n = static_cast<double>(s.total_trials());
  for (std::size_t i = 0; i < s.total_trials(); ++i) {
    const TrialValues v = sample_trial(s, i);
    su += v.numbers[0], su2 += v.numbers[0] * v.numbers[0];
    sn += v.numbers[1], sn2 += v.numbers[1] * v.numbers[1];
    lo = std::min(lo, v.numbers[0]), hi = std::max(hi, v.numbers[0]);
  }
  // Uniform on [-1, 3] mm: mean 1 mm, sd 4/sqrt(12) mm; standard errors ~ 0.008 and 0.006 mm.
  EXPECT_NEAR(su / n, 1e-3, 4e-5);
  EXPECT_NEAR(std::sqrt(su2 / n - su * su / n / n), 4e-3 / std::sqrt(12.0), 4e-5);
  EXPECT_GE(lo, -1e-3);
  EXPECT_LT(hi, 3e-3);
  EXPECT_NEAR(sn / n, 2.0, 0.015);  // standard error 0.0035 N
  EXPECT_NEAR(std::sqrt(sn2 / n - sn * sn / n / n), 0.5, 0.015);
}

TEST(Sampling, ATrialsValuesDependOnlyOnItsIndex) {
  const SweepDefinition s = sweep_of("  u: {uniform: [0, 1]}\n  n: {normal: {mean: 0, std: 1}}\n");
  const TrialValues a = sample_trial(s, 1234);
  for (std::size_t i = 0; i < 50; ++i) sample_trial(s, i);  // other trials in between
  const TrialValues b = sample_trial(s, 1234);
  EXPECT_EQ(a.texts, b.texts);
  EXPECT_EQ(a.seed, 7u + 1234u);
  EXPECT_NE(sample_trial(s, 1235).texts, a.texts);
  // Adding a parameter changes no other parameter's draws.
  const SweepDefinition more = sweep_of("  u: {uniform: [0, 1]}\n  n: {normal: {mean: 0, std: 1}}\n  w: {uniform: [5, 6]}\n");
  const TrialValues c = sample_trial(more, 1234);
  EXPECT_EQ(c.texts[0], a.texts[0]);
  EXPECT_EQ(c.texts[1], a.texts[1]);
  // The text passed on is the SI number, exactly.
  EXPECT_EQ(std::stod(a.texts[0]), a.numbers[0]);
}

TEST(Sampling, GridsVisitEveryCombinationEquallyTheLastFastest) {
  const SweepDefinition s = sweep_of("  a: {grid: [1, 2]}\n  b: {grid: [x, y, z]}\n", 4);
  ASSERT_EQ(s.total_trials(), 24u);
  std::map<std::pair<std::string, std::string>, int> seen;
  for (std::size_t i = 0; i < s.total_trials(); ++i) {
    const TrialValues v = sample_trial(s, i);
    ++seen[{v.texts[0], v.texts[1]}];
  }
  EXPECT_EQ(seen.size(), 6u);
  for (const auto& [k, count] : seen) EXPECT_EQ(count, 4) << k.first << k.second;
  EXPECT_EQ(sample_trial(s, 0).texts, (std::vector<std::string>{"1", "x"}));
  EXPECT_EQ(sample_trial(s, 1).texts, (std::vector<std::string>{"1", "y"}));
  EXPECT_EQ(sample_trial(s, 3).texts, (std::vector<std::string>{"2", "x"}));
}

TEST(Sampling, OverridesSplitIntoSkillParametersAndWorldFields) {
  const SweepDefinition s = sweep_of("  entry_depth: 5 mm\n  start.position_error.x: {grid: [1 mm]}\n", 1);
  std::vector<skill::Override> skill, world;
  overrides_of(s, sample_trial(s, 0), skill, world);
  ASSERT_EQ(skill.size(), 1u);
  ASSERT_EQ(world.size(), 1u);
  EXPECT_EQ(skill[0].name, "entry_depth");
  EXPECT_EQ(skill[0].value, "5 mm");
  EXPECT_EQ(world[0].name, "start.position_error.x");
  EXPECT_EQ(world[0].value, "1 mm");
}

TEST(Sampling, OverrideTextsAreTheSkillsThenTheWorldsAsSmpRunTakesThem) {
  const SweepDefinition s = sweep_of(
      "  start.position_error.x: {grid: [1 mm]}\n  entry_depth: 5 mm\n  goal_detection: false\n",
      1);
  EXPECT_EQ(override_texts(s, sample_trial(s, 0)),
            (std::vector<std::string>{"entry_depth=5 mm", "goal_detection=false",
                                      "start.position_error.x=1 mm"}));
}

TEST(SeedRange, WrapsOnlyPastTheLastSeedAndOverlapsOnlyWhereTheyShareOne) {
  EXPECT_FALSE((SeedRange{UINT64_MAX - 3, 4}.wraps()));  // the last four seeds
  EXPECT_TRUE((SeedRange{UINT64_MAX - 3, 5}.wraps()));
  EXPECT_TRUE((SeedRange{UINT64_MAX, 2}.wraps()));
  EXPECT_FALSE((SeedRange{UINT64_MAX, 0}.wraps()));
  EXPECT_EQ((SeedRange{UINT64_MAX - 3, 4}.last()), UINT64_MAX);
  EXPECT_EQ((SeedRange{7, 3}.text()), "7..9");
  EXPECT_TRUE(overlap({100, 4}, {103, 1}));
  EXPECT_FALSE(overlap({100, 4}, {104, 8}));
  EXPECT_FALSE(overlap({100, 4}, {100, 0}));
  EXPECT_FALSE(overlap({0, 10}, {UINT64_MAX - 9, 10}));
  EXPECT_TRUE(overlap({UINT64_MAX - 9, 10}, {UINT64_MAX, 1}));
}

}  // namespace
}  // namespace smp::montecarlo
