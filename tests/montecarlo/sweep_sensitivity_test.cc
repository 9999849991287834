#include "smp/montecarlo/sweep_sensitivity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>

#include "smp/report/gnuplot.h"
#include "sweep_test_folders.h"

namespace smp::montecarlo {
namespace {

// A synthetic sweep whose answer is known: `a` decides the outcome (success when a < 0.3), `b`
// is drawn and has no effect, `c` is a grid of names with no effect. 100 trials per grid value:
// 400 in all, so a and b have 8 bins of 50 trials.
SweepDefinition threshold_sweep() {
  const SweepLoad l = load_sweep_text(
      "sweep: known\nskill: k.yaml\ntrials: 100\nseed: 3\nparameters:\n"
      "  a: {uniform: [0, 1]}\n  b: {uniform: [0, 1]}\n  c: {grid: [red, green, blue, yellow]}\n"
      "  d: {fixed: 2 mm}\n",
      "known.yaml");
  EXPECT_TRUE(l.sweep) << l.diagnostics.text();
  return *l.sweep;
}

std::vector<TrialResult> threshold_results(const SweepDefinition& s, int always = -1) {
  std::vector<TrialResult> out;
  for (std::size_t i = 0; i < s.total_trials(); ++i) {
    TrialResult r;
    r.values = sample_trial(s, i);
    const bool ok = always >= 0 ? always == 1 : r.values.numbers[0] < 0.3;
    r.summary.result = ok ? "success" : "failure";
    r.summary.final_state = ok ? "mated" : "timed_out";
    out.push_back(r);
  }
  return out;
}

const ParameterSensitivity& ranked_parameter(const SweepSensitivity& s, const std::string& name) {
  for (const ParameterSensitivity& p : s.ranking)
    if (p.name == name) return p;
  throw std::runtime_error("no " + name + " in the ranking");
}

TEST(SweepSensitivity, BinaryEntropyAndMutualInformationOfSmallTables) {
  EXPECT_DOUBLE_EQ(binary_entropy_bits(0.5), 1.0);
  EXPECT_EQ(binary_entropy_bits(0.0), 0.0);
  EXPECT_EQ(binary_entropy_bits(1.0), 0.0);
  EXPECT_NEAR(binary_entropy_bits(0.3), 0.8812908992306927, 1e-15);
  SuccessBin all, none, half;
  all.trials = none.trials = half.trials = 10;
  all.successes = 10;
  half.successes = 5;
  // The bin decides the outcome: I = H(S) = 1 bit; the same rate everywhere: 0.
  EXPECT_NEAR(mutual_information_bits({all, none}), 1.0, 1e-15);
  EXPECT_EQ(mutual_information_bits({half, half}), 0.0);
  // 10/10, 0/10 and 5/10: H(S) = 1, H(S | B) = 1/3 (only the third bin is uncertain).
  EXPECT_NEAR(mutual_information_bits({all, none, half}), 2.0 / 3.0, 1e-15);
  SuccessBin empty;
  EXPECT_NEAR(mutual_information_bits({all, empty, none}), 1.0, 1e-15);  // no trials: nothing
}

// Two bins of 10 trials, 3 and 7 successes: under the shuffles the first bin's successes X are
// hypergeometric (20 trials, 10 successes, 10 drawn), so the exact p is P(I(X) >= I(3)) =
// P(X <= 3) + P(X >= 7) = 33052 / 184756 = 0.1789. 99 999 shuffles estimate it with a standard
// error of 0.0012: 0.005 is 4 of them.
TEST(SweepSensitivity, PermutationPMatchesTheExactHypergeometricP) {
  SuccessBin first, second;
  first.trials = second.trials = 10;
  first.successes = 3;
  second.successes = 7;
  const double observed = mutual_information_bits({first, second});
  double exact = 0.0;
  const auto choose = [](int n, int k) {
    double c = 1.0;
    for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
    return c;
  };
  for (int x = 0; x <= 10; ++x) {
    SuccessBin one = first, two = second;
    one.successes = static_cast<std::size_t>(x);
    two.successes = static_cast<std::size_t>(10 - x);
    if (mutual_information_bits({one, two}) >= observed - 1e-12)
      exact += choose(10, x) * choose(10, 10 - x) / choose(20, 10);
  }
  EXPECT_NEAR(exact, 33052.0 / 184756.0, 1e-12);
  const PermutationTest test = permutation_test({first, second}, 99'999);
  EXPECT_NEAR(test.p, exact, 0.005);
  // Nothing to shuffle: p = 1.
  EXPECT_EQ(permutation_test({first}, 999).p, 1.0);
  SuccessBin all = first;
  all.successes = all.trials;
  EXPECT_EQ(permutation_test({all, all}, 999).p, 1.0);
}

// The threshold at a = 0.3 with 8 bins of 50 trials: the first two bins (a up to the 25 %
// quantile) all succeed, the third holds the threshold, the last five all fail. With p the
// sweep's success rate, the third bin's is q = 8 p - 2 and I = H(p) - H(q) / 8 exactly (the
// closed form from the bins: H(S | B) is the third bin's H(q) with weight 1/8). At p = 0.3 that
// is 0.8813 - 0.9710 / 8 = 0.7599 bits: the binning loses 0.12 bits of H(0.3) = 0.8813.
TEST(SweepSensitivity, KnownThresholdRanksFirstWithItsClosedFormInformation) {
  const SweepDefinition s = threshold_sweep();
  const auto results = threshold_results(s);
  ASSERT_EQ(results.size(), 400u);
  const SweepSensitivity sens = sweep_sensitivity(s, results);
  ASSERT_EQ(sens.ranking.size(), 3u);  // d is fixed: not ranked
  const ParameterSensitivity& a = sens.ranking[0];
  EXPECT_EQ(a.name, "a");
  const double p = static_cast<double>(sens.successes) / 400.0;
  ASSERT_GT(p, 0.25);  // the threshold falls in the third bin (else the closed form differs)
  ASSERT_LT(p, 0.375);
  ASSERT_EQ(a.bins.size(), 8u);
  EXPECT_EQ(a.bins[0].successes, 50u);
  EXPECT_EQ(a.bins[1].successes, 50u);
  EXPECT_EQ(a.bins[3].successes, 0u);
  const double q = 8.0 * p - 2.0;
  const double closed_form = binary_entropy_bits(p) - binary_entropy_bits(q) / 8.0;
  EXPECT_NEAR(a.mutual_information_bits, closed_form, 1e-12);
  // And near the population's value: p is 0.3 within a binomial standard error of 0.023, which
  // moves I by dI/dp = H'(0.3) - H'(0.4) = 0.64 bits per unit: 0.045 bits is 3 standard errors.
  EXPECT_NEAR(a.mutual_information_bits, binary_entropy_bits(0.3) - binary_entropy_bits(0.4) / 8.0,
              0.045);
  EXPECT_NEAR(a.share_of_outcome_entropy, closed_form / binary_entropy_bits(p), 1e-12);
  EXPECT_NEAR(sens.outcome_entropy_bits, binary_entropy_bits(p), 1e-15);
  // No shuffle of 400 outcomes comes near 0.76 bits: p is the smallest 999 shuffles can give.
  EXPECT_LT(a.permutation_p, 0.01);
  EXPECT_DOUBLE_EQ(a.permutation_p, 1.0 / 1000.0);
  EXPECT_EQ(a.evidence, SensitivityEvidence::kDependence);
  // b and c have no effect: no evidence, and an information near the plug-in estimate's bias
  // (bins - 1) / (2 N ln 2) (Miller 1955): 0.0126 bits for b's 8 bins, 0.0054 for c's 4. The
  // shuffles' mean estimates that bias (chi-squared with bins - 1 degrees of freedom over 2 N
  // ln 2; 999 of them give it to 2 %): within 15 %.
  for (const auto& [name, bins] : {std::pair<std::string, double>{"b", 8}, {"c", 4}}) {
    const ParameterSensitivity& x = ranked_parameter(sens, name);
    const double bias = (bins - 1.0) / (2.0 * 400.0 * std::log(2.0));
    EXPECT_GT(x.permutation_p, 0.05) << name;
    EXPECT_EQ(x.evidence, SensitivityEvidence::kNoEvidence) << name;
    EXPECT_LT(x.mutual_information_bits, 0.05) << name;
    EXPECT_NEAR(x.permutation_mean_bits, bias, 0.15 * bias) << name;
    EXPECT_LT(x.mutual_information_bits, a.mutual_information_bits / 10.0) << name;
  }
  EXPECT_FALSE(ranked_parameter(sens, "c").numeric);  // a grid of names
  EXPECT_EQ(ranked_parameter(sens, "c").bins.size(), 4u);
  EXPECT_EQ(ranked_parameter(sens, "c").bins[2].label, "blue");
}

TEST(SweepSensitivity, AnOutcomeThatDidNotVaryRanksWithoutNumbers) {
  const SweepDefinition s = threshold_sweep();
  for (const int always : {1, 0}) {
    const auto results = threshold_results(s, always);
    const SweepSensitivity sens = sweep_sensitivity(s, results);
    EXPECT_FALSE(sens.outcome_varied());
    EXPECT_EQ(sens.outcome_entropy_bits, 0.0);
    ASSERT_EQ(sens.ranking.size(), 3u);
    EXPECT_EQ(sens.ranking[0].name, "a");  // file order: nothing to rank by
    for (const ParameterSensitivity& p : sens.ranking) {
      EXPECT_EQ(p.mutual_information_bits, 0.0);
      EXPECT_TRUE(std::isnan(p.share_of_outcome_entropy));
      EXPECT_TRUE(std::isnan(p.permutation_p));
      EXPECT_EQ(p.evidence, SensitivityEvidence::kOutcomeDidNotVary);
    }
    EXPECT_TRUE(sensitivity_lines(sens).empty());
    const auto j = nlohmann::json::parse(summary_json(s, results, {1.0, 1}));
    ASSERT_EQ(j["sensitivity"].size(), 3u);
    const auto& first = j["sensitivity"][0];
    EXPECT_EQ(first["mutual_information_bits"], 0.0);
    EXPECT_TRUE(first["share_of_outcome_entropy"].is_null());
    EXPECT_TRUE(first["permutation_p"].is_null());
    EXPECT_EQ(first["evidence"], "outcome did not vary");
    EXPECT_EQ(first["bins"][0]["rate"], always == 1 ? 1.0 : 0.0);
  }
  // No trials at all, and no drawn parameter: nothing ranked, nothing printed.
  const SweepSensitivity none = sweep_sensitivity(s, {});
  EXPECT_EQ(none.trials, 0u);
  EXPECT_TRUE(sensitivity_lines(none).empty());
  const SweepLoad fixed = load_sweep_text(
      "sweep: f\nskill: k.yaml\ntrials: 20\nparameters:\n  d: {fixed: 2 mm}\n", "f.yaml");
  ASSERT_TRUE(fixed.sweep) << fixed.diagnostics.text();
  auto results = threshold_results(*fixed.sweep, 1);
  results[0].summary.result = "failure";
  EXPECT_TRUE(sweep_sensitivity(*fixed.sweep, results).ranking.empty());
  EXPECT_TRUE(sensitivity_lines(sweep_sensitivity(*fixed.sweep, results)).empty());
}

TEST(SweepSensitivity, SummaryJsonHasTheRankingAndKeepsItsKeys) {
  const SweepDefinition s = threshold_sweep();
  const auto results = threshold_results(s);
  const std::string text = summary_json(s, results, {120.0, 2});
  const auto j = nlohmann::json::parse(text);
  for (const char* key :
       {"sweep", "trials", "successes", "success_rate", "success_rate_wilson95", "goal_detection",
        "final_states", "errors", "insertion_time_s", "peak_force_n", "ursim_robot", "jobs",
        "wall_time_s", "trials_per_minute", "parameters"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_TRUE(j["sensitivity_measure"].is_string());
  EXPECT_NE(j["sensitivity_measure"].get<std::string>().find("Cover & Thomas"), std::string::npos);
  const auto& ranking = j["sensitivity"];
  ASSERT_EQ(ranking.size(), 3u);
  EXPECT_EQ(ranking[0]["rank"], 1);
  EXPECT_EQ(ranking[0]["name"], "a");
  for (const auto& p : ranking) {
    for (const char* key : {"name", "unit", "mutual_information_bits", "share_of_outcome_entropy",
                            "permutation_p", "permutation_mean_bits", "evidence", "bins"})
      EXPECT_TRUE(p.contains(key)) << key;
    for (const auto& b : p["bins"])
      for (const char* key : {"label", "low", "high", "trials", "successes", "rate", "wilson95"})
        EXPECT_TRUE(b.contains(key)) << key;
  }
  // Its bins are the parameter's "success" bins.
  EXPECT_EQ(ranking[0]["bins"], j["parameters"][0]["success"]);
  EXPECT_EQ(ranking[0]["evidence"], "dependence");
  EXPECT_EQ(ranking[1]["evidence"], "no evidence");
  // c's names: no numbers (null), the value as its label.
  const auto& c = ranking[1]["name"] == "c" ? ranking[1] : ranking[2];
  EXPECT_TRUE(c["bins"][0]["low"].is_null());
  EXPECT_EQ(c["bins"][0]["label"], "red");
  // The same results, the same bytes: the shuffles are seeded.
  EXPECT_EQ(summary_json(s, results, {120.0, 2}), text);
  EXPECT_EQ(sensitivity_json(sweep_sensitivity(s, results)).dump(),
            sensitivity_json(sweep_sensitivity(s, results)).dump());
}

TEST(SweepSensitivity, ConsoleLinesNameTheTopParametersAndTheirBins) {
  const SweepDefinition s = threshold_sweep();
  const auto lines = sensitivity_lines(sweep_sensitivity(s, threshold_results(s)));
  ASSERT_EQ(lines.size(), 4u);  // the heading and the three drawn parameters
  EXPECT_NE(lines[0].find("999 shuffles"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("1. a"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("p 0.001;"), std::string::npos) << lines[1];
  // a's lowest bin all succeeded, its highest none did.
  EXPECT_NE(lines[1].find("; 100 % (50/50) at "), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find(", 0 % (0/50) at "), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("no evidence"), std::string::npos) << lines[2];
  const std::string& c = lines[2].find(" c ") != std::string::npos ? lines[2] : lines[3];
  EXPECT_NE(c.find("best "), std::string::npos) << c;
  EXPECT_NE(c.find("worst "), std::string::npos) << c;
  EXPECT_EQ(sensitivity_lines(sweep_sensitivity(s, threshold_results(s)), 1).size(), 3u);
}

TEST(SweepSensitivity, PlotsTheTopParametersInOneFigure) {
  const SweepDefinition s = threshold_sweep();
  const auto folder = test::fresh_folder("sensitivity_plot");
  try {
    const std::string png =
        write_sensitivity_plot(s, sweep_sensitivity(s, threshold_results(s)), folder.string());
    EXPECT_EQ(png, (folder / "sensitivity.png").string());
    EXPECT_GT(std::filesystem::file_size(png), 1000u);
  } catch (const report::GnuplotError& e) {
    GTEST_SKIP() << e.what();
  }
  // Three blocks, one per panel (gnuplot's index), the grid's names quoted.
  const std::string data = test::text_of_file(folder / "sensitivity.dat");
  EXPECT_NE(data.find("# 1. a\n"), std::string::npos);
  EXPECT_NE(data.find("\"yellow\"\n"), std::string::npos);
  const std::string script = test::text_of_file(folder / "sensitivity.gp");
  EXPECT_NE(script.find("set multiplot layout 1,3"), std::string::npos);
  EXPECT_NE(script.find("index 2"), std::string::npos);
  std::filesystem::remove_all(folder);
  // No drawn parameter: no figure.
  const SweepLoad fixed = load_sweep_text(
      "sweep: f\nskill: k.yaml\ntrials: 20\nparameters:\n  d: {fixed: 2 mm}\n", "f.yaml");
  ASSERT_TRUE(fixed.sweep);
  EXPECT_EQ(write_sensitivity_plot(
                *fixed.sweep, sweep_sensitivity(*fixed.sweep, threshold_results(*fixed.sweep, 1)),
                folder.string()),
            "");
}

// False goals where b > 0.8 (a goal declared, the part not seated), successes where a < 0.3:
// the success table ranks a first, the false goals' table b; without a false goal summary.json's
// false_goal_sensitivity is null.
TEST(SweepSensitivity, FalseGoalsGetTheirOwnRankingOfWhatTheyDependOn) {
  const SweepDefinition s = threshold_sweep();
  std::vector<TrialResult> results = threshold_results(s);
  for (TrialResult& r : results) r.summary.seated = r.summary.result == "success";  // no false goal
  const std::string without = summary_json(s, results, {1.0, 1});
  EXPECT_NE(without.find("\"false_goal_sensitivity\": null"), std::string::npos);
  std::size_t false_goals = 0;
  for (TrialResult& r : results) {
    const bool ok = r.summary.result == "success";
    if (!ok && r.values.numbers[1] > 0.8) {  // a goal declared, not seated
      r.summary.result = "success";
      ++false_goals;
    }
  }
  ASSERT_GT(false_goals, 20u);
  const SweepSensitivity fg = false_goal_sensitivity(s, results);
  EXPECT_EQ(fg.successes, false_goals);
  ASSERT_FALSE(fg.ranking.empty());
  EXPECT_EQ(fg.ranking.front().name, "b");
  EXPECT_EQ(fg.ranking.front().evidence, SensitivityEvidence::kDependence);
  EXPECT_LT(fg.ranking.front().permutation_p, 0.01);
  EXPECT_EQ(ranked_parameter(fg, "c").evidence, SensitivityEvidence::kNoEvidence);
  const std::vector<std::string> lines = sensitivity_lines(fg);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0].rfind("false goals: mutual information of a false goal", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("(summary.json's false_goal_sensitivity)"), std::string::npos);
  const std::string with = summary_json(s, results, {1.0, 1});
  EXPECT_NE(with.find("\"false_goal_sensitivity\": ["), std::string::npos);
}

}  // namespace
}  // namespace smp::montecarlo
