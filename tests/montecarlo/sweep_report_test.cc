#include "smp/montecarlo/sweep_report.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "smp/montecarlo/results_table.h"
#include "smp/report/gnuplot.h"

namespace smp::montecarlo {
namespace {

SweepDefinition definition() {
  const SweepLoad l = load_sweep_text(
      "sweep: s\nskill: k.yaml\ntrials: 40\nseed: 10\nparameters:\n"
      "  start.position_error.x: {uniform: [-2 mm, 2 mm]}\n  mode: {grid: [a, b]}\n",
      "s.yaml");
  EXPECT_TRUE(l.sweep) << l.diagnostics.text();
  return *l.sweep;
}

// Synthetic results: success when |x| < 1 mm; trial 3 declares a goal without being seated,
// trial 5 is seated but never declared it, trial 7 could not run.
std::vector<TrialResult> results_of(const SweepDefinition& s) {
  std::vector<TrialResult> out;
  for (std::size_t i = 0; i < s.total_trials(); ++i) {
    TrialResult r;
    r.values = sample_trial(s, i);
    const bool ok = std::abs(r.values.numbers[0]) < 1e-3 && i != 5;
    r.summary.result = ok || i == 3 ? "success" : "failure";
    r.summary.final_state = ok || i == 3 ? "mated" : "timed_out";
    r.summary.seated = (ok && i != 3) || i == 5;
    r.summary.goal_time_s = r.summary.result == "success" ? std::optional<double>(10.0 + i % 5) : std::nullopt;
    r.summary.peak_force_n = 5.0 + static_cast<double>(i % 3);
    if (i == 7) r.error = "MuJoCo refused the model";
    out.push_back(r);
  }
  return out;
}

TEST(SweepReport, GoalOutcomesCompareTheDeclaredGoalWithGroundTruth) {
  const SweepDefinition s = definition();
  const auto results = results_of(s);
  EXPECT_EQ(goal_outcome(results[3]), GoalOutcome::kFalsePositive);
  EXPECT_EQ(goal_outcome(results[5]), GoalOutcome::kFalseNegative);
  EXPECT_EQ(tally(results).count(GoalOutcome::kFalsePositive), 1u);
  EXPECT_EQ(tally(results).errors, 1u);
  EXPECT_EQ(goal_outcome(results[7]), GoalOutcome::kTrueNegative);  // an error is no goal
}

TEST(SweepReport, SuccessBinsCountEveryTrialOnceAndFollowTheValue) {
  const SweepDefinition s = definition();
  const auto results = results_of(s);
  const auto bins = success_by_parameter(s, results, 0, 8);
  ASSERT_EQ(bins.size(), 8u);  // 80 trials: 8 bins of 10
  std::size_t trials = 0;
  for (std::size_t b = 0; b < bins.size(); ++b) {
    trials += bins[b].trials;
    EXPECT_EQ(bins[b].trials, 10u);
    if (b > 0) {
      EXPECT_GE(bins[b].low, bins[b - 1].high);  // ordered, in mm
    }
    EXPECT_LE(bins[b].wilson.low, static_cast<double>(bins[b].successes) / bins[b].trials);
  }
  EXPECT_EQ(trials, results.size());
  EXPECT_GT(bins.front().low, -2.0 - 1e-9);  // mm, the unit of the file
  // The outer bins (|x| > 1 mm) fail, the middle ones succeed.
  EXPECT_LE(bins.front().successes, 1u);
  EXPECT_GE(bins[4].successes, 8u);
  const auto grid = success_by_parameter(s, results, 1);
  ASSERT_EQ(grid.size(), 2u);
  EXPECT_EQ(grid[0].label, "a");
  EXPECT_EQ(grid[0].trials + grid[1].trials, results.size());
}

TEST(SweepReport, ResultsCsvHasOneRowPerTrialWithTheExactValues) {
  const SweepDefinition s = definition();
  const auto results = results_of(s);
  const std::string csv = results_csv(s, results);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "trial,seed,start.position_error.x,mode,result,final_state,from_state,reason,goal,"
            "seated,insertion_depth_m,goal_time_s,sim_time_s,peak_force_n,error,rerun");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(results.size()) + 1);
  const std::string row0 = csv.substr(csv.find('\n') + 1, csv.find('\n', csv.find('\n') + 1) - csv.find('\n') - 1);
  EXPECT_EQ(row0.substr(0, row0.find(',', 5) + 1), "0,10," + results[0].values.texts[0] + ",");
  EXPECT_NE(csv.find("7,17,"), std::string::npos);
  EXPECT_NE(csv.find(",error,timed_out,,,tn,"), std::string::npos);
  EXPECT_NE(csv.find("MuJoCo refused the model"), std::string::npos);
}

// The rerun column: the trial's `smp run` command line, its drawn number in 17 digits (reads
// back to the same double), a value with a space quoted for the shell, a cell with a comma
// quoted for CSV; the world as given, else the sweep's, else none.
TEST(SweepReport, ResultsCsvRerunColumnIsTheTrialsSmpRunCommand) {
  const SweepLoad l = load_sweep_text(
      "sweep: r\nskill: k.yaml\nworld: w.yaml\ntrials: 2\nseed: 7\nmax_time: 2.5 s\n"
      "parameters:\n  start.position_error.x: {uniform: [-2 mm, 2 mm]}\n"
      "  approach_speed: {grid: [5 mm/s, 8 mm/s]}\n"
      "  start.rotation_error: {grid: [\"[0, 1 deg, 0]\"]}\n",
      "r.yaml");
  ASSERT_TRUE(l.sweep) << l.diagnostics.text();
  const SweepDefinition& s = *l.sweep;
  std::vector<TrialResult> results;
  for (std::size_t i = 0; i < s.total_trials(); ++i)
    results.push_back({sample_trial(s, i), {}, {}});
  const TrialValues& v = results[3].values;
  const std::string x = v.texts[0];
  EXPECT_EQ(std::strtod(x.c_str(), nullptr), v.numbers[0]) << x << " does not read back exactly";
  const std::string command = fmt::format(
      "smp run k.yaml --world w.yaml --seed 10 --set 'approach_speed=8 mm/s' --set "
      "start.position_error.x={} --set 'start.rotation_error=[0, 1 deg, 0]' --max-time 2.5",
      x);
  EXPECT_EQ(trial_rerun_command(s, v, "w.yaml"), command);
  const std::string csv = results_csv(s, results);
  const std::size_t row3 = csv.find("\n3,10,");
  ASSERT_NE(row3, std::string::npos) << csv;
  const std::string row = csv.substr(row3 + 1, csv.find('\n', row3 + 1) - row3 - 1);
  EXPECT_TRUE(row.ends_with(",\"" + command + "\"")) << row;
  EXPECT_NE(results_csv(s, results, "other.yaml").find("--world other.yaml --seed 10"),
            std::string::npos);

  // Read back as `smp sweep rerun` reads it: the command is the rerun cell, quoting undone.
  const ResultsTable table = parse_results_csv(csv, "results.csv");
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(table.columns.back(), "rerun");
  ASSERT_EQ(table.find_trial(3), 3u);
  EXPECT_EQ(table.rows[3].back(), command);
  EXPECT_EQ(table.rows[3][static_cast<std::size_t>(table.index("seed"))], "10");
  EXPECT_FALSE(table.find_trial(4));
  EXPECT_EQ(table.trial_ranges(), "0-3");
}

TEST(SweepReport, ResultsTableReadsCsvQuotingAndSaysWhereItIsBroken) {
  const ResultsTable t =
      parse_results_csv("trial,note\r\n0,\"a, \"\"b\"\"\nc\"\n2,x\n\n5,\n6,y", "r.csv");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"trial", "note"}));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0][1], "a, \"b\"\nc");
  EXPECT_EQ(t.row_lines, (std::vector<std::size_t>{2, 4, 6, 7}));
  EXPECT_EQ(t.rows[2][1], "");
  EXPECT_EQ(t.trial_ranges(), "0, 2, 5-6");
  EXPECT_EQ(t.find_trial(2), 1u);
  const auto fails = [](const std::string& text, const std::string& message) {
    try {
      parse_results_csv(text, "r.csv");
      ADD_FAILURE() << "no error for " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  fails("trial,note\n0,\"open\n", "r.csv:2: a quote is not closed");
  fails("trial,note\n0,a\n1,b,c\n", "r.csv:3: 3 cells, the header has 2");
  fails("", "r.csv: empty file, not a sweep's results");
}

TEST(SweepReport, SummaryCountsSuccessesOutcomesAndTimes) {
  const SweepDefinition s = definition();
  const auto results = results_of(s);
  std::size_t successes = 0, fp = 0;
  for (const auto& r : results) {
    successes += r.error.empty() && r.summary.result == "success";
    fp += goal_outcome(r) == GoalOutcome::kFalsePositive;
  }
  const auto j = nlohmann::json::parse(summary_json(s, results, {120.0, 2}));
  EXPECT_EQ(j["sweep"], "s");
  EXPECT_EQ(j["file"], "s.yaml");
  EXPECT_TRUE(j["world"].is_null());  // the skill's default world
  EXPECT_EQ(j["seed"], 10);
  EXPECT_EQ(j["trials"], 80);
  EXPECT_EQ(j["successes"], successes);
  EXPECT_EQ(j["success_rate"].get<double>(), static_cast<double>(successes) / 80.0);
  const Interval ci = wilson_interval(successes, 80);
  EXPECT_EQ(j["success_rate_wilson95"], nlohmann::json::array({ci.low, ci.high}));
  EXPECT_EQ(j["goal_detection"]["false_positives"], fp);
  EXPECT_EQ(j["goal_detection"]["true_positives"], successes - fp);
  EXPECT_EQ(j["goal_detection"]["false_negatives"], 1);  // trial 5
  EXPECT_EQ(fp, 1u);
  EXPECT_EQ(j["errors"], 1);
  EXPECT_EQ(j["final_states"]["error"], 1);
  EXPECT_EQ(j["final_states"]["mated"].get<std::size_t>() +
                j["final_states"]["timed_out"].get<std::size_t>(),
            79u);
  EXPECT_EQ(j["jobs"], 2);
  EXPECT_EQ(j["wall_time_s"], 120.0);
  EXPECT_EQ(j["trials_per_minute"], 40.0);  // 80 in 120 s
  EXPECT_EQ(j["peak_force_n"], nlohmann::json::parse(R"({"median": 6, "p95": 7, "max": 7})"));
  EXPECT_EQ(j["insertion_time_s"]["max"], 14.0);
  ASSERT_EQ(j["parameters"].size(), 2u);
  const auto& x = j["parameters"][0];
  EXPECT_EQ(x["name"], "start.position_error.x");
  EXPECT_EQ(x["distribution"], "uniform");
  EXPECT_EQ(x["unit"], "mm");
  EXPECT_EQ(x["low"].get<double>(), -2e-3);
  ASSERT_EQ(x["success"].size(), 8u);  // the bins of success_by_parameter
  const auto bins = success_by_parameter(s, results, 0);
  EXPECT_EQ(x["success"][0]["label"], bins[0].label);
  EXPECT_EQ(x["success"][0]["trials"], 10);
  EXPECT_EQ(x["success"][0]["low"].get<double>(), bins[0].low);
  const auto& mode = j["parameters"][1];
  EXPECT_EQ(mode["values"], nlohmann::json::array({"a", "b"}));
  EXPECT_FALSE(mode.contains("low"));
  EXPECT_EQ(mode["success"][1]["label"], "b");
}

TEST(SweepReport, PlotsOneFigurePerSweptParameter) {
  const SweepDefinition s = definition();
  const auto results = results_of(s);
  const auto dir = std::filesystem::temp_directory_path() / "smp_sweep_plots_test";
  std::filesystem::remove_all(dir);
  try {
    const auto files = write_success_plots(s, results, dir.string());
    ASSERT_EQ(files.size(), 2u);
    for (const auto& f : files) EXPECT_GT(std::filesystem::file_size(f), 1000u) << f;
  } catch (const report::GnuplotError& e) {
    GTEST_SKIP() << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smp::montecarlo
