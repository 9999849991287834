#include "smp/montecarlo/sweep_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace smp::montecarlo {
namespace {

TEST(SweepFile, ReadsEveryDistributionInSIWithTheUnitItWasWrittenIn) {
  const std::string text =
      "sweep: s\n"
      "skill: ../skills/dconnector_9pin.yaml\n"
      "trials: 25\n"
      "seed: 1000\n"
      "max_time: 40 s\n"
      "parameters:\n"
      "  start.position_error.x: {uniform: [-1 mm, 1 mm]}\n"
      "  start.rotation_error.y: {normal: {mean: 0 deg, std: 0.3 deg}}\n"
      "  dsub.clearance: 0.2 mm\n"
      "  goal_detection: {grid: [true, false]}\n"
      "  entry_depth: {grid: [4 mm, 5 mm, 5.5 mm]}\n";
  const SweepLoad l = load_sweep_text(text, "sweeps/s.yaml");
  ASSERT_TRUE(l.sweep) << l.diagnostics.text();
  const SweepDefinition& s = *l.sweep;
  EXPECT_EQ(s.skill, "skills/dconnector_9pin.yaml");  // relative to the sweep file
  EXPECT_EQ(s.trials, 25);
  EXPECT_EQ(s.seed, 1000u);
  EXPECT_DOUBLE_EQ(s.max_time, 40.0);
  ASSERT_EQ(s.parameters.size(), 5u);
  const Distribution& x = s.parameters[0].distribution;
  EXPECT_EQ(x.kind, DistributionKind::kUniform);
  EXPECT_DOUBLE_EQ(x.low, -1e-3);
  EXPECT_DOUBLE_EQ(x.high, 1e-3);
  EXPECT_EQ(x.unit, "mm");
  EXPECT_DOUBLE_EQ(x.unit_scale, 1e-3);
  EXPECT_TRUE(s.parameters[0].world);
  const Distribution& r = s.parameters[1].distribution;
  EXPECT_EQ(r.kind, DistributionKind::kNormal);
  EXPECT_NEAR(r.std, 0.3 * std::numbers::pi / 180, 1e-15);
  EXPECT_EQ(s.parameters[2].distribution.kind, DistributionKind::kFixed);
  EXPECT_EQ(s.parameters[2].distribution.values[0], "0.2 mm");
  EXPECT_FALSE(s.parameters[3].world);
  EXPECT_TRUE(std::isnan(s.parameters[3].distribution.numbers[0]));  // a boolean
  EXPECT_DOUBLE_EQ(s.parameters[4].distribution.numbers[2], 5.5e-3);
  EXPECT_EQ(s.grid_points(), 6u);
  EXPECT_EQ(s.total_trials(), 150u);
}

TEST(SweepFile, ErrorsSayWhereAndWhat) {
  const std::string text =
      "sweep: s\n"
      "skill: a.yaml\n"
      "trials: 0\n"
      "parameters:\n"
      "  a: {uniform: [1 mm, 1 deg]}\n"
      "  b: {normal: {mean: 0, std: -1}}\n"
      "  c: {gird: [1, 2]}\n"
      "  d: {uniform: [2, 1]}\n"
      "trails: 3\n";
  const SweepLoad l = load_sweep_text(text, "s.yaml");
  EXPECT_FALSE(l.sweep);
  const auto& all = l.diagnostics.all();
  ASSERT_EQ(all.size(), 6u) << l.diagnostics.text();
  EXPECT_EQ(all[0].text(), "s.yaml:9:1: error: sweep file: unknown key 'trails'; did you mean 'trials'?");
  EXPECT_EQ(all[1].text(), "s.yaml:3:9: error: trials = 0 is out of range [1, inf)");
  EXPECT_EQ(all[2].text(),
            "s.yaml:5:23: error: parameter 'a': uniform: '1 deg' is an angle, '1 mm' a length");
  EXPECT_EQ(all[3].text(), "s.yaml:6:30: error: parameter 'b': normal.std: must be > 0");
  EXPECT_EQ(all[4].text(),
            "s.yaml:7:7: error: parameter 'c': unknown distribution 'gird', expected 'fixed', "
            "'uniform', 'normal' or 'grid'; did you mean 'grid'?");
  EXPECT_EQ(all[5].text(), "s.yaml:8:16: error: parameter 'd': uniform: low must be below high");
}

// The sweep's name becomes its output folder (runs/NAME-<time>): it may not climb out of it.
TEST(SweepFile, ANameThatIsNotAFolderNameIsRefused) {
  const auto first = [](const std::string& name) {
    const SweepLoad l = load_sweep_text("sweep: " + name + "\nskill: a.yaml\ntrials: 1\n", "s.yaml");
    EXPECT_FALSE(l.sweep);
    return l.diagnostics.all().empty() ? std::string() : l.diagnostics.all()[0].text();
  };
  EXPECT_EQ(first("\"../../escaped\""),
            "s.yaml:1:8: error: sweep: '../../escaped' names the output folder runs/NAME-<time>: "
            "no '/', '\\' or '..' in it");
  EXPECT_EQ(first("a/b"),
            "s.yaml:1:8: error: sweep: 'a/b' names the output folder runs/NAME-<time>: no '/', "
            "'\\' or '..' in it");
  EXPECT_EQ(first("\"\""), "s.yaml:1:8: error: sweep: '' is empty: it names the output folder");
  EXPECT_TRUE(load_sweep_text("sweep: de9-goal_v2.1\nskill: a.yaml\ntrials: 1\n", "s.yaml").sweep);
}

TEST(SweepFile, SeedsThatWouldWrapPastTheLastSeedAreRefused) {
  const SweepLoad wraps =
      load_sweep_text("sweep: s\nskill: a.yaml\ntrials: 3\nseed: 18446744073709551614\n", "s.yaml");
  ASSERT_FALSE(wraps.sweep);
  EXPECT_EQ(wraps.diagnostics.all()[0].text(),
            "s.yaml:4:7: error: seed: 3 trials from seed 18446744073709551614 pass the last seed, "
            "2^64 - 1, and would wrap onto seeds 0, 1, ...");
  EXPECT_TRUE(
      load_sweep_text("sweep: s\nskill: a.yaml\ntrials: 2\nseed: 18446744073709551614\n", "s.yaml")
          .sweep);
}

TEST(SweepFile, TheTopLevelKeysAreReadByTheirTable) {
  const SweepLoad l = load_sweep_text(
      "sweep: s\nskill: a.yaml\nworld: w/b.yaml\ntrials: 1\nseed: 18446744073709551615\n"
      "max_time: 2 min\n",
      "d/s.yaml");
  ASSERT_TRUE(l.sweep) << l.diagnostics.text();
  EXPECT_EQ(l.sweep->skill, "d/a.yaml");
  EXPECT_EQ(l.sweep->world, "d/w/b.yaml");
  EXPECT_EQ(l.sweep->seed, 18446744073709551615u);  // every 64-bit seed (one trial: no wrap)
  EXPECT_DOUBLE_EQ(l.sweep->max_time, 120.0);

  const SweepLoad bad =
      load_sweep_text("sweep: [s]\nskill: a.yaml\ntrials: 2\nseed: -1\nmax_time: 3 mm\n", "s.yaml");
  const auto& all = bad.diagnostics.all();
  ASSERT_EQ(all.size(), 3u) << bad.diagnostics.text();
  EXPECT_EQ(all[0].text(), "s.yaml:1:8: error: sweep: expected text, got a list of 1");
  EXPECT_EQ(all[1].text(), "s.yaml:4:7: error: seed = -1 is out of range [0, 2^64 - 1]");
  EXPECT_EQ(all[2].text(),
            "s.yaml:5:11: error: max_time: expected a time such as '50 ms', got a length ('3 mm')");

  std::vector<std::string> names;
  for (const ParamInfo& p : sweep_fields()) names.emplace_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"sweep", "description", "skill", "world", "trials",
                                             "seed", "max_time"}));
}

TEST(SweepFile, RequiredKeysAreNamed) {
  const SweepLoad l = load_sweep_text("sweep: s\ntrials: 3\n", "s.yaml");
  ASSERT_FALSE(l.sweep);
  EXPECT_EQ(l.diagnostics.all()[0].text(),
            "s.yaml: error: missing 'skill: FILE' (the skill file, relative to this file)");
}

TEST(SweepFile, TheProjectsSweepsAndExperimentsLoad) {
  for (const char* path : {"sweeps/dconnector_9pin.yaml", "sweeps/dconnector_25pin.yaml",
                           "experiments/twenty_insertions_9pin.yaml", "experiments/twenty_insertions_25pin.yaml",
                           "experiments/robustness_perpendicular.yaml", "experiments/robustness_axis.yaml",
                           "experiments/robustness_bias.yaml"}) {
    const SweepLoad l = load_sweep_file(std::string(SMP_SOURCE_DIR) + "/" + path);
    EXPECT_TRUE(l.sweep) << path << "\n" << l.diagnostics.text();
    EXPECT_TRUE(l.diagnostics.all().empty()) << l.diagnostics.text();
  }
}

}  // namespace
}  // namespace smp::montecarlo
