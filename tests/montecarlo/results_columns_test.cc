// results.csv's columns declared once (montecarlo/results_columns.h): the header results_csv
// writes is the table's, and each column's kind is what its cells hold.
#include "smp/montecarlo/results_columns.h"

#include <gtest/gtest.h>

#include <charconv>

#include "smp/montecarlo/results_table.h"
#include "smp/montecarlo/sweep_report.h"

namespace smp::montecarlo {
namespace {

SweepDefinition two_parameter_sweep() {
  const SweepLoad l = load_sweep_text(
      "sweep: s\nskill: k.yaml\ntrials: 4\nseed: 3\nparameters:\n"
      "  start.position_error.x: {uniform: [-2 mm, 2 mm]}\n  mode: {grid: [a, b]}\n",
      "s.yaml");
  EXPECT_TRUE(l.sweep) << l.diagnostics.text();
  return *l.sweep;
}

bool whole(const std::string& c) {
  unsigned long long n = 0;
  const auto [end, e] = std::from_chars(c.data(), c.data() + c.size(), n);
  return e == std::errc() && end == c.data() + c.size();
}

bool number_or_empty(const std::string& c) {
  if (c.empty()) return true;
  double x = 0.0;
  const auto [end, e] = std::from_chars(c.data(), c.data() + c.size(), x);
  return e == std::errc() && end == c.data() + c.size();
}

TEST(ResultsColumns, TheHeaderIsTheTablesWithTheParametersAfterTheSeed) {
  const SweepDefinition s = two_parameter_sweep();
  const ResultsTable t = parse_results_csv(results_csv(s, {}), "results.csv");
  EXPECT_EQ(t.columns, results_columns(s));
  ASSERT_EQ(t.columns.size(), 2 + 2 + kOutcomeColumns.size());
  EXPECT_EQ(t.columns[2], "start.position_error.x");
  EXPECT_EQ(t.columns[4], "result");
  EXPECT_EQ(t.columns.back(), "rerun");
}

TEST(ResultsColumns, EachColumnsCellsAreOfItsKind) {
  const SweepDefinition s = two_parameter_sweep();
  std::vector<TrialResult> results;
  for (std::size_t i = 0; i < s.total_trials(); ++i) {
    TrialResult r;
    r.values = sample_trial(s, i);
    r.summary.result = i % 3 ? "success" : "failure";
    r.summary.final_state = "mated";
    r.summary.seated = i % 3 != 0;
    if (i == 5) r.summary.seated.reset();
    r.summary.insertion_depth_m = 1e-3 * static_cast<double>(i);
    if (i % 3) r.summary.goal_time_s = 0.5 + static_cast<double>(i);
    r.summary.sim_time_s = 1.0 + static_cast<double>(i);
    r.summary.peak_force_n = 3.0;
    if (i == 6) r.error = "cannot run, \"quoted\"";
    results.push_back(r);
  }
  const ResultsTable t = parse_results_csv(results_csv(s, results, "w.yaml"), "results.csv");
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const std::optional<CellKind> kind = column_kind(s, t.columns[c]);
    ASSERT_TRUE(kind) << t.columns[c];
    for (const auto& row : t.rows) {
      const std::string& cell = row[c];
      switch (*kind) {
        case CellKind::kWhole: EXPECT_TRUE(whole(cell)) << t.columns[c] << " '" << cell << "'"; break;
        case CellKind::kNumber:
          EXPECT_TRUE(number_or_empty(cell)) << t.columns[c] << " '" << cell << "'";
          break;
        case CellKind::kFlag:
          EXPECT_TRUE(cell == "0" || cell == "1" || cell.empty()) << t.columns[c] << " '" << cell << "'";
          break;
        case CellKind::kDrawn:
        case CellKind::kText: break;
      }
    }
  }
  EXPECT_EQ(column_kind(s, "mode"), CellKind::kDrawn);
  EXPECT_EQ(column_kind(s, "seed"), CellKind::kWhole);
  EXPECT_EQ(column_kind(s, "seated"), CellKind::kFlag);
  EXPECT_FALSE(column_kind(s, "no_such_column"));
}

TEST(ResultsColumns, ATrialCountPastTheSeedsOrTheLimitIsRefusedWithWhy) {
  SweepDefinition s = two_parameter_sweep();
  EXPECT_FALSE(s.trial_count_problem());
  s.trials = static_cast<int>(kMaxTrials);  // times 2 grid points
  ASSERT_TRUE(s.trial_count_problem());
  EXPECT_EQ(*s.trial_count_problem(), "20000000 trials with the 2 grid points, more than 10000000");
  s.trials = 4;
  s.seed = UINT64_MAX - 3;  // 8 seeds from here wrap
  ASSERT_TRUE(s.trial_count_problem());
  EXPECT_NE(s.trial_count_problem()->find("past the last seed 2^64 - 1"), std::string::npos);
}

}  // namespace
}  // namespace smp::montecarlo
