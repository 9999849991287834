// `smp tune`'s and smp.tune's --trials, --evaluations and --held-out on a loaded tune file
// (tests/tune_files/fast_peg_tune.yaml: 2 training trials from seed 100, 4 held-out from seed
// 5000, population 5, 11 evaluations): applied, or refused with the CLI's message; the first
// training trial's check; the resume command and the output folder.
#include "smp/montecarlo/tune_overrides.h"

#include <gtest/gtest.h>

#include <regex>

namespace smp::montecarlo {
namespace {

const std::string kFile = std::string(SMP_SOURCE_DIR) + "/tests/tune_files/fast_peg_tune.yaml";

TuneDefinition fast_peg() {
  const TuneLoad l = load_tune_file(kFile);
  EXPECT_TRUE(l.tune) << l.diagnostics.text();
  return *l.tune;
}

TEST(TuneOverrides, NoneLeaveTheFilesNumbers) {
  TuneDefinition t = fast_peg();
  EXPECT_EQ(apply_tune_overrides(t, {}), std::nullopt);
  EXPECT_EQ(t.training.trials, 2);
  EXPECT_EQ(t.budget.evaluations, 11);
  EXPECT_EQ(t.held_out_trials, 4);
}

TEST(TuneOverrides, ReplaceTheFilesNumbers) {
  TuneDefinition t = fast_peg();
  EXPECT_EQ(apply_tune_overrides(t, {3, 6, 7}), std::nullopt);
  EXPECT_EQ(t.training.trials, 3);
  EXPECT_EQ(t.budget.evaluations, 6);  // the start and one generation of 5
  EXPECT_EQ(t.held_out_trials, 7);
  EXPECT_EQ(t.held_out().total_trials(), 7u);
  EXPECT_EQ(t.held_out().seed, 5000u);
}

TEST(TuneOverrides, RefuseFewerEvaluationsThanTheStartAndOneGeneration) {
  TuneDefinition t = fast_peg();
  EXPECT_EQ(apply_tune_overrides(t, {std::nullopt, 5, std::nullopt}),
            "--evaluations 5 is fewer than the start and one generation of the population's 5 "
            "(at least 6)");
}

TEST(TuneOverrides, RefuseTrainingSeedsThatOverlapTheHeldOutSeeds) {
  TuneDefinition t = fast_peg();
  EXPECT_EQ(apply_tune_overrides(t, {4901, std::nullopt, std::nullopt}),
            "--trials or --held-out make the training seeds 100..5000 overlap the held-out seeds "
            "5000..5003");
  TuneDefinition last_seed_before = fast_peg();  // 100..4999: next to 5000, not over it
  EXPECT_EQ(apply_tune_overrides(last_seed_before, {4900, std::nullopt, std::nullopt}),
            std::nullopt);
}

TEST(TuneOverrides, RefuseANumberOutOfItsRange) {
  TuneDefinition t = fast_peg();
  EXPECT_EQ(apply_tune_overrides(t, {0, std::nullopt, std::nullopt}),
            "--trials: 0 is not a whole number from 1 to 10000000");
  EXPECT_EQ(apply_tune_overrides(t, {std::nullopt, 1'000'001, std::nullopt}),
            "--evaluations: 1000001 is not a whole number from 1 to 1000000");
  EXPECT_EQ(apply_tune_overrides(t, {std::nullopt, std::nullopt, -4}),
            "--held-out: -4 is not a whole number from 1 to 10000000");
  EXPECT_EQ(t.training.trials, 2);  // refused before anything changed
  EXPECT_EQ(t.held_out_trials, 4);
}

TEST(TuneOverrides, FirstTrainingTrialLoadsWithTheSkillsOwnValues) {
  const TuneDefinition t = fast_peg();
  EXPECT_EQ(first_training_trial_error(t), std::nullopt);
  TuneDefinition refused = fast_peg();
  refused.search.at(0).current = -0.01;  // approach_speed -10 mm/s: the skill refuses it
  const std::optional<Diagnostic> e = first_training_trial_error(refused);
  ASSERT_TRUE(e);
  EXPECT_NE(e->text().find("trial 0 (seed 100)"), std::string::npos) << e->text();
  EXPECT_NE(e->text().find("approach_speed"), std::string::npos) << e->text();
}

TEST(TuneOverrides, ResumeCommandRepeatsTheOverridesGiven) {
  EXPECT_EQ(tune_resume_command("tunes/a.yaml", "runs/a", {}),
            "smp tune tunes/a.yaml --resume runs/a");
  EXPECT_EQ(tune_resume_command("tunes/a.yaml", "runs/a", {2, std::nullopt, 4}),
            "smp tune tunes/a.yaml --resume runs/a --trials 2 --held-out 4");
  EXPECT_EQ(tune_resume_command("a.yaml", "out", {2, 30, 4}),
            "smp tune a.yaml --resume out --trials 2 --evaluations 30 --held-out 4");
}

TEST(TuneOverrides, OutFolderIsOutElseTheResumedElseTimestamped) {
  const TuneDefinition t = fast_peg();
  EXPECT_EQ(tune_out_folder(t, "here", "there"), "here");
  EXPECT_EQ(tune_out_folder(t, "", "there"), "there");
  const std::string stamped = tune_out_folder(t, "", "");
  EXPECT_TRUE(std::regex_match(stamped, std::regex(R"(runs/fast_peg-\d{8}-\d{6})"))) << stamped;
}

}  // namespace
}  // namespace smp::montecarlo
