// montecarlo::compare_runs: two results.csv of the same trials, row by row.
#include "smp/montecarlo/sweep_compare.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>

namespace smp::montecarlo {
namespace {

const std::string kHeader =
    "trial,seed,start.position_error.x,physics.timestep,result,final_state,from_state,reason,"
    "goal,seated,insertion_depth_m,goal_time_s,sim_time_s,peak_force_n,error,rerun\n";

std::string row(int trial, const std::string& timestep, bool success, double goal_time, double peak,
                const std::string& seed_offset = "") {
  const std::string seed = std::to_string(100 + trial) + seed_offset;
  return success ? fmt::format("{},{},0.001,{},success,mated,seating,mated,tp,1,0.006,{},{},{},,\n",
                               trial, seed, timestep, goal_time, goal_time, peak)
                 : fmt::format("{},{},0.001,{},failure,timed_out,seating,time limit,tn,0,0.001,,30,{},,\n",
                               trial, seed, timestep, peak);
}

ResultsTable table(const std::string& rows) { return parse_results_csv(kHeader + rows, "t.csv"); }

TEST(SweepCompare, TheSameTrialsAreIndistinguishableAndTheDifferingColumnIsNamed) {
  std::string a, b;
  for (int i = 0; i < 40; ++i) {
    a += row(i, "0.000125", i != 7, 2.0 + 0.01 * i, 60.0 + i);
    b += row(i, "0.0005", i != 7, 2.0 + 0.01 * i + 0.001, 60.0 + i);
  }
  const SweepComparison c = compare_runs(table(a), "fine", table(b), "coarse");
  EXPECT_EQ(c.trials, 40u);
  EXPECT_EQ(c.same_outcome, 40u);
  EXPECT_EQ(c.reference.successes, 39u);
  EXPECT_EQ(c.other.successes, 39u);
  EXPECT_DOUBLE_EQ(c.success_p, 1.0);
  EXPECT_NEAR(c.goal_time_difference_p95, 0.001, 1e-9);
  EXPECT_GT(c.goal_time.p_value, 0.9);
  EXPECT_DOUBLE_EQ(c.peak_force.statistic, 0.0);
  EXPECT_TRUE(c.indistinguishable());
  ASSERT_EQ(c.differing_columns.size(), 1u);
  EXPECT_EQ(c.differing_columns[0], "physics.timestep");
  EXPECT_NEAR(c.reference.goal_time_median, 2.20, 1e-12);  // the 20th of 39: trial 20
}

TEST(SweepCompare, FailuresOnlyOneRunHasAndSlowerGoalsAreFound) {
  std::string a, b;
  for (int i = 0; i < 60; ++i) {
    a += row(i, "0.000125", true, 2.0 + 0.01 * i, 60.0);
    b += row(i, "0.001", i % 6 != 0, 3.0 + 0.01 * i, 80.0);  // 10 failures, a second slower
  }
  const SweepComparison c = compare_runs(table(a), "fine", table(b), "coarse");
  EXPECT_EQ(c.only_reference_succeeded, 10u);
  EXPECT_EQ(c.only_other_succeeded, 0u);
  EXPECT_NEAR(c.success_p, 2.0 / 1024.0, 1e-12);
  EXPECT_EQ(c.same_outcome, 50u);
  EXPECT_LT(c.goal_time.p_value, 1e-6);
  EXPECT_DOUBLE_EQ(c.peak_force.statistic, 1.0);
  EXPECT_FALSE(c.indistinguishable());
  const std::string md = comparison_markdown({c});
  EXPECT_NE(md.find("| fine | 60/60"), std::string::npos) << md;
  EXPECT_NE(md.find("| coarse | 50/60"), std::string::npos) << md;
  EXPECT_NE(md.find("differs"), std::string::npos);
}

TEST(SweepCompare, OtherTrialsOrSeedsAreNotRunsOfTheSameTrials) {
  const ResultsTable a = table(row(0, "1", true, 2, 50) + row(1, "1", true, 2, 50));
  EXPECT_THROW(compare_runs(a, "a", table(row(0, "1", true, 2, 50)), "b"), std::runtime_error);
  EXPECT_THROW(
      compare_runs(a, "a", table(row(0, "1", true, 2, 50) + row(2, "1", true, 2, 50)), "b"),
      std::runtime_error);
  EXPECT_THROW(
      compare_runs(a, "a", table(row(0, "1", true, 2, 50) + row(1, "1", true, 2, 50, "9")), "b"),
      std::runtime_error);
  EXPECT_NO_THROW(compare_runs(a, "a", table(row(1, "1", true, 2, 50) + row(0, "1", true, 2, 50)),
                               "b"));  // any row order
  EXPECT_THROW(compare_runs(a, "a", parse_results_csv("trial,seed\n0,100\n1,101\n", "x"), "x"),
               std::runtime_error);
}

}  // namespace
}  // namespace smp::montecarlo
