#pragma once
// What broke the skill (docs/sweeps.md, "Sensitivity"): for each parameter a sweep draws (not
// fixed), the success rate in the bins of its values (success_by_parameter, sweep_report.h) and
// how much the outcome depends on it, ranked. Reporting only: strings and allocation are fine.
//
// The measure is the mutual information I(S; B) between a trial's success S and the bin B its
// value fell in, in bits, estimated from the bins' contingency table (the plug-in estimate; Cover
// & Thomas, Elements of Information Theory, 2nd ed., ch. 2): I = H(S) - H(S | B), 0 when the
// success rate is the same in every bin, H(S) when the bin decides the outcome. It takes any
// shape of dependence (a threshold, a window, a categorical grid's one bad value), unlike a
// regression's slope. Its share of the outcome's entropy, I / H(S), is in [0, 1].
// The plug-in estimate is biased upwards for a parameter with no effect (by about
// (bins - 1) / (2 N ln 2) bits, Miller 1955), so the evidence comes from a permutation test: the
// trials' outcomes are shuffled over the bins (the bins' sizes and the number of successes kept)
// kSensitivityPermutations times with a fixed seed, and p = (1 + shuffles whose I >= the
// observed I) / (1 + shuffles) (Phipson & Smyth 2010, "Permutation p-values should never be
// zero"). The same results give the same p, byte for byte. p >= kSensitivityAlpha: no evidence
// that the outcome depends on the parameter.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "smp/montecarlo/sweep_file.h"
#include "smp/montecarlo/sweep_report.h"
#include "smp/trace/json.h"

namespace smp::montecarlo {

inline constexpr std::size_t kSensitivityPermutations = 999;
inline constexpr std::uint64_t kSensitivitySeed = 0x5e9517171;  // the shuffles' (SplitMix64)
inline constexpr double kSensitivityAlpha = 0.05;  // p below it: evidence of a dependence

enum class SensitivityEvidence {
  kDependence,         // permutation p < kSensitivityAlpha
  kNoEvidence,         // p >= kSensitivityAlpha
  kOutcomeDidNotVary,  // every trial succeeded, or every one failed: nothing to depend on
};
std::string_view evidence_name(SensitivityEvidence e) noexcept;  // "dependence", ...

struct ParameterSensitivity {
  std::size_t parameter = 0;  // its index in the sweep's parameters
  std::string name, unit;     // unit: as the file wrote it ("mm"; empty: SI or not a number)
  DistributionKind distribution = DistributionKind::kUniform;
  bool numeric = true;  // false: a grid of values that are not numbers (categorical)
  std::vector<SuccessBin> bins;
  double mutual_information_bits = 0.0;   // I(S; B), bits
  double share_of_outcome_entropy = 0.0;  // I / H(S); NaN when H(S) = 0
  double permutation_p = 1.0;             // NaN when the outcome did not vary
  double permutation_mean_bits = 0.0;     // the shuffles' mean I: what no effect shows; NaN too
  SensitivityEvidence evidence = SensitivityEvidence::kOutcomeDidNotVary;
};

struct SweepSensitivity {
  std::string outcome = "success";        // what is counted: "success", or "a false goal"
  std::string key = "sensitivity";        // summary.json's key of its ranking
  std::size_t trials = 0, successes = 0;  // successes: trials with that outcome
  double outcome_entropy_bits = 0.0;  // H(S), bits
  std::size_t permutations = kSensitivityPermutations;
  // Every parameter that is not fixed, by mutual information, largest first (ties: file order).
  std::vector<ParameterSensitivity> ranking;
  bool outcome_varied() const { return successes > 0 && successes < trials; }
};

// H(p) = -p log2 p - (1 - p) log2 (1 - p), bits; 0 at p = 0 and 1.
double binary_entropy_bits(double p);

// I(S; B) in bits from the bins' trials and successes (bins without trials add nothing).
double mutual_information_bits(const std::vector<SuccessBin>& bins);

// The permutation test of mutual_information_bits(bins) (above): p and the shuffles' mean I.
// p = 1 when the outcome did not vary or there is one bin.
struct PermutationTest {
  double p = 1.0;
  double mean_bits = 0.0;
};
PermutationTest permutation_test(const std::vector<SuccessBin>& bins, std::size_t permutations,
                                 std::uint64_t seed = kSensitivitySeed);

SweepSensitivity sweep_sensitivity(const SweepDefinition& sweep,
                                   const std::vector<TrialResult>& results,
                                   std::size_t permutations = kSensitivityPermutations);

// The same table for false goals (a goal declared with the part not seated, by ground truth):
// the outcome counted is a false goal, over every trial; summary.json's
// "false_goal_sensitivity", which says what a sweep's false goals depend on (a success table
// counts a false goal as a success, and cannot).
SweepSensitivity false_goal_sensitivity(const SweepDefinition& sweep,
                                        const std::vector<TrialResult>& results,
                                        std::size_t permutations = kSensitivityPermutations);

// What summary.json's "sensitivity_measure" says: the measure, its test and their references.
std::string sensitivity_measure(const SweepSensitivity& s);
// summary.json's "sensitivity": the ranking, one object per parameter (rank, name, unit,
// mutual_information_bits, share_of_outcome_entropy, permutation_p, permutation_mean_bits,
// evidence, bins). Not finite numbers are null.
json::Json sensitivity_json(const SweepSensitivity& s);

// The console's table, a line each: a heading, then the `top` first parameters with their
// information, p and success rate in their lowest and highest bins (a categorical grid: best
// and worst) and their worst when it is neither; none when the outcome did not vary or no
// parameter is drawn.
std::vector<std::string> sensitivity_lines(const SweepSensitivity& s, std::size_t top = 3);

// sensitivity.png (with sensitivity.dat and sensitivity.gp) into out_dir: the success rate
// against each of the `top` first parameters of the ranking, side by side, with 95 % Wilson
// intervals. Returns the PNG's path; "" when no parameter is drawn (nothing written).
// @throw GnuplotError, std::runtime_error for an unwritable folder.
std::string write_sensitivity_plot(const SweepDefinition& sweep, const SweepSensitivity& s,
                                   const std::string& out_dir,
                                   const std::string& gnuplot = "gnuplot", std::size_t top = 3);

}  // namespace smp::montecarlo
