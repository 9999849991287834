// montecarlo::trial_results_of and csv_line: results.csv read back gives the sweep's summary.json
// again, and its rows write back to the same bytes (what `smp sweep merge` relies on).
#include "smp/montecarlo/results_rows.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace smp::montecarlo {
namespace {

SweepDefinition definition() {
  const SweepLoad l = load_sweep_text(
      "sweep: s\nskill: k.yaml\ntrials: 15\nseed: 10\nparameters:\n"
      "  start.position_error.x: {uniform: [-2 mm, 2 mm]}\n  mode: {grid: [a, b]}\n"
      "  approach_speed: {grid: [5 mm/s, 8 mm/s]}\n",
      "s.yaml");
  EXPECT_TRUE(l.sweep) << l.diagnostics.text();
  return *l.sweep;
}

// Every kind of row: successes, failures, a false goal, a missed goal, no ground truth, a trial
// that could not run (its message with a comma, a quote and a newline), a state name to quote.
std::vector<TrialResult> results_of(const SweepDefinition& s) {
  std::vector<TrialResult> out;
  for (std::size_t i = 0; i < s.total_trials(); ++i) {
    TrialResult r;
    r.values = sample_trial(s, i);
    const bool ok = r.values.numbers[0] < 1e-3;
    r.summary.result = ok ? "success" : "failure";
    r.summary.final_state = i == 4 ? "lift, \"clear\"" : ok ? "mated" : "timed_out";
    r.summary.seated = ok != (i == 7);  // trial 7: a false goal or a missed one
    if (i == 11) r.summary.seated.reset();
    r.summary.insertion_depth_m = i == 11 ? std::nullopt : std::optional<double>(1e-3 / (i + 3));
    r.summary.goal_time_s = ok ? std::optional<double>(1.0 / (i + 7)) : std::nullopt;
    r.summary.sim_time_s = 0.1 * static_cast<double>(i) + 1.0 / 3.0;
    r.summary.peak_force_n = 5.0 + 1.0 / static_cast<double>(i + 1);
    r.summary.transitions.push_back({0.5, "approach", r.summary.final_state, "done"});
    // Why the run ended, as summary.json says it: a robot's fault with a comma to quote.
    r.summary.reason = i == 5 ? "robot fault: stale_state, 10 cycles" : ok ? "mated" : "time limit";
    if (i == 9) r.error = "MuJoCo refused, \"the model\"\nat line 3";
    out.push_back(r);
  }
  return out;
}

TEST(ResultsRows, ReadBackTheyGiveTheSameSummaryAndTheSameBytes) {
  const SweepDefinition s = definition();
  const std::vector<TrialResult> results = results_of(s);
  const std::string csv = results_csv(s, results, "w.yaml");
  const ResultsTable table = parse_results_csv(csv, "results.csv");
  const std::vector<TrialResult> back = trial_results_of(s, table, "results.csv");
  ASSERT_EQ(back.size(), results.size());
  EXPECT_EQ(back[9].error, results[9].error);
  EXPECT_EQ(back[4].summary.final_state, "lift, \"clear\"");
  EXPECT_EQ(back[5].summary.reason, "robot fault: stale_state, 10 cycles");
  EXPECT_EQ(back[0].summary.reason, results[0].summary.reason);
  EXPECT_FALSE(back[11].summary.seated);
  EXPECT_EQ(back[3].summary.sim_time_s, results[3].summary.sim_time_s);  // bit for bit
  EXPECT_EQ(summary_json(s, back, {12.5, 2}), summary_json(s, results, {12.5, 2}));
  std::string again = csv_line(table.columns);
  for (const auto& row : table.rows) again += csv_line(row);
  EXPECT_EQ(again, csv);
}

TEST(ResultsRows, ARowThatIsNotTheSweepsIsRefusedAtItsLine) {
  const SweepDefinition s = definition();
  const std::vector<TrialResult> results = results_of(s);
  const ResultsTable good = parse_results_csv(results_csv(s, results), "r.csv");
  const auto refusal = [&](std::size_t row, const char* column, const std::string& cell) {
    ResultsTable t = good;
    t.rows[row][static_cast<std::size_t>(t.index(column))] = cell;
    try {
      trial_results_of(s, t, "r.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("not refused");
  };
  EXPECT_EQ(refusal(2, "seed", "99"), "r.csv:4: trial 2 has seed 99, the sweep gives it 12");
  EXPECT_EQ(refusal(2, "mode", "c"),
            "r.csv:4: trial 2 has mode = 'c', the sweep draws " + sample_trial(s, 2).texts[1]);
  EXPECT_EQ(refusal(0, "trial", "60"), "r.csv:2: trial '60' is not one of the sweep's trials 0-59");
  const std::string goal(outcome_name(goal_outcome(results[1])));
  const std::string wrong = goal == "fp" ? "tn" : "fp";
  EXPECT_EQ(refusal(1, "goal", wrong), "r.csv:3: trial 1 has goal '" + wrong +
                                           "', its result and seated cells make it '" + goal + "'");
  EXPECT_EQ(refusal(1, "peak_force_n", "5 N"), "r.csv:3: peak_force_n '5 N' is not a number");

  const SweepLoad other = load_sweep_text(
      "sweep: s\nskill: k.yaml\ntrials: 15\nseed: 10\nparameters:\n  mode: {grid: [a, b]}\n",
      "s.yaml");
  ASSERT_TRUE(other.sweep);
  EXPECT_THROW(trial_results_of(*other.sweep, good, "r.csv"), std::runtime_error);  // its header
}

}  // namespace
}  // namespace smp::montecarlo
