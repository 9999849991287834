#include "smp/montecarlo/sweep_sensitivity.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "smp/montecarlo/sampling.h"
#include "smp/report/gnuplot.h"

namespace smp::montecarlo {
namespace {

// A parameter's contingency table: per bin its trials and successes, and the totals.
struct OutcomeTable {
  std::vector<std::size_t> trials, successes;
  std::size_t n = 0, s = 0;
};

OutcomeTable outcome_table(const std::vector<SuccessBin>& bins) {
  OutcomeTable t;
  for (const SuccessBin& b : bins) {
    t.trials.push_back(b.trials);
    t.successes.push_back(b.successes);
    t.n += b.trials;
    t.s += b.successes;
  }
  return t;
}

// I(S; B) in bits of a table whose successes per bin are `successes` (the bins' sizes, n and s
// are the table's): sum over the cells of p(b, s) log2(p(b, s) / (p(b) p(s))), in bin order.
double table_information_bits(const OutcomeTable& t, const std::vector<std::size_t>& successes) {
  if (t.n == 0) return 0.0;
  const double n = static_cast<double>(t.n);
  const double column[2] = {static_cast<double>(t.s), static_cast<double>(t.n - t.s)};
  double sum = 0.0;
  for (std::size_t k = 0; k < t.trials.size(); ++k) {
    const std::size_t cell[2] = {successes[k], t.trials[k] - successes[k]};
    for (int c = 0; c < 2; ++c) {
      if (cell[c] == 0) continue;
      const double m = static_cast<double>(cell[c]);
      sum += m / n * std::log2(m * n / (static_cast<double>(t.trials[k]) * column[c]));
    }
  }
  return std::max(0.0, sum);  // rounding may leave -1e-17 for a table with no dependence
}

double share_of(std::size_t part, std::size_t whole) {  // NaN (null) when whole is 0
  return whole ? static_cast<double>(part) / static_cast<double>(whole) : NAN;
}

json::Json sensitivity_bin_json(const SuccessBin& b) {
  return {
      {"label", b.label},
      {"low", json::number(b.low)},
      {"high", json::number(b.high)},
      {"trials", b.trials},
      {"successes", b.successes},
      {"rate", json::number(share_of(b.successes, b.trials))},
      {"wilson95", json::Json::array({json::number(b.wilson.low), json::number(b.wilson.high)})}};
}

// A bin as the console names it: a grid's value as written, else its range in the file's unit.
std::string bin_place(const ParameterSensitivity& p, const SuccessBin& b) {
  if (p.distribution == DistributionKind::kGrid || p.unit.empty()) return b.label;
  return b.label + " " + p.unit;
}

std::string bin_rate(const ParameterSensitivity& p, const SuccessBin& b) {
  return fmt::format("{:.0f} % ({}/{}) at {}", 100.0 * share_of(b.successes, b.trials), b.successes,
                     b.trials, bin_place(p, b));
}

std::string p_text(const ParameterSensitivity& p) {
  return fmt::format("p {:.3f}{}", p.permutation_p,
                     p.evidence == SensitivityEvidence::kNoEvidence ? ", no evidence" : "");
}

// A label inside a gnuplot data file's double quotes.
std::string data_label(std::string s) {
  std::replace(s.begin(), s.end(), '"', '\'');
  return "\"" + s + "\"";
}

}  // namespace

std::string_view evidence_name(SensitivityEvidence e) noexcept {
  switch (e) {
    case SensitivityEvidence::kDependence: return "dependence";
    case SensitivityEvidence::kNoEvidence: return "no evidence";
    case SensitivityEvidence::kOutcomeDidNotVary: return "outcome did not vary";
  }
  return "?";
}

double binary_entropy_bits(double p) {
  if (!(p > 0.0 && p < 1.0)) return 0.0;
  return -p * std::log2(p) - (1.0 - p) * std::log2(1.0 - p);
}

double mutual_information_bits(const std::vector<SuccessBin>& bins) {
  const OutcomeTable t = outcome_table(bins);
  return table_information_bits(t, t.successes);
}

PermutationTest permutation_test(const std::vector<SuccessBin>& bins, std::size_t permutations,
                                 std::uint64_t seed) {
  const OutcomeTable t = outcome_table(bins);
  const std::size_t used = static_cast<std::size_t>(
      std::count_if(t.trials.begin(), t.trials.end(), [](std::size_t n) { return n > 0; }));
  if (t.s == 0 || t.s == t.n || used < 2 || permutations == 0) return {1.0, 0.0};
  const double observed = table_information_bits(t, t.successes);
  // The same table with its bins reordered gives the same I summed in another order: equal to
  // within rounding, and as large.
  const double tolerance = 1e-12 * std::max(1.0, observed);
  // A shuffle of the outcomes over the trials is a uniform choice of which positions (the
  // trials laid out bin after bin) hold the successes, or the failures, whichever are fewer:
  // a partial Fisher-Yates shuffle of those m positions, O(m log bins) per shuffle.
  const bool draw_successes = t.s <= t.n - t.s;
  const std::size_t m = draw_successes ? t.s : t.n - t.s;
  std::vector<std::size_t> ends(t.trials.size());  // one past each bin's last position
  std::partial_sum(t.trials.begin(), t.trials.end(), ends.begin());
  std::vector<std::size_t> positions(t.n);
  std::iota(positions.begin(), positions.end(), std::size_t{0});
  SplitMix64 random(seed);
  std::vector<std::size_t> drawn(t.trials.size()), successes(t.trials.size());
  std::size_t as_large = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < permutations; ++k) {
    std::fill(drawn.begin(), drawn.end(), 0);
    for (std::size_t i = 0; i < m; ++i) {
      // (the modulo's bias is under n / 2^64: none that shows)
      const std::size_t j = i + static_cast<std::size_t>(random.next() % (t.n - i));
      std::swap(positions[i], positions[j]);
      ++drawn[static_cast<std::size_t>(std::upper_bound(ends.begin(), ends.end(), positions[i]) -
                                       ends.begin())];
    }
    for (std::size_t b = 0; b < drawn.size(); ++b)
      successes[b] = draw_successes ? drawn[b] : t.trials[b] - drawn[b];
    const double shuffled = table_information_bits(t, successes);
    sum += shuffled;
    as_large += shuffled >= observed - tolerance ? 1 : 0;
  }
  const double count = static_cast<double>(permutations);
  return {(1.0 + static_cast<double>(as_large)) / (1.0 + count), sum / count};
}

SweepSensitivity sweep_sensitivity(const SweepDefinition& sweep,
                                   const std::vector<TrialResult>& results,
                                   std::size_t permutations) {
  SweepSensitivity out;
  out.trials = results.size();
  out.successes = tally(results).successes;
  out.outcome_entropy_bits = binary_entropy_bits(share_of(out.successes, out.trials));
  out.permutations = permutations;
  for (std::size_t k = 0; k < sweep.parameters.size(); ++k) {
    const SweptParameter& swept = sweep.parameters[k];
    if (swept.distribution.kind == DistributionKind::kFixed) continue;
    ParameterSensitivity p;
    p.parameter = k;
    p.name = swept.name;
    p.unit = swept.distribution.unit;
    p.distribution = swept.distribution.kind;
    p.bins = success_by_parameter(sweep, results, k);
    for (const SuccessBin& b : p.bins) p.numeric = p.numeric && std::isfinite(b.centre);
    p.mutual_information_bits = mutual_information_bits(p.bins);
    if (!out.outcome_varied()) {
      p.share_of_outcome_entropy = p.permutation_p = p.permutation_mean_bits = NAN;
      p.evidence = SensitivityEvidence::kOutcomeDidNotVary;
    } else {
      const OutcomeTable t = outcome_table(p.bins);
      const double entropy = binary_entropy_bits(share_of(t.s, t.n));
      p.share_of_outcome_entropy = entropy > 0.0 ? p.mutual_information_bits / entropy : NAN;
      const PermutationTest test = permutation_test(p.bins, permutations);
      p.permutation_p = test.p;
      p.permutation_mean_bits = test.mean_bits;
      p.evidence = test.p < kSensitivityAlpha ? SensitivityEvidence::kDependence
                                              : SensitivityEvidence::kNoEvidence;
    }
    out.ranking.push_back(std::move(p));
  }
  std::stable_sort(out.ranking.begin(), out.ranking.end(),
                   [](const ParameterSensitivity& a, const ParameterSensitivity& b) {
                     return a.mutual_information_bits > b.mutual_information_bits;
                   });
  return out;
}

SweepSensitivity false_goal_sensitivity(const SweepDefinition& sweep,
                                        const std::vector<TrialResult>& results,
                                        std::size_t permutations) {
  // Each trial as a success exactly when it declared a false goal: the same values, so the same
  // bins (they are of the values, not of the outcome).
  std::vector<TrialResult> marked;
  marked.reserve(results.size());
  for (const TrialResult& r : results) {
    TrialResult m;
    m.values = r.values;
    m.summary.result = goal_outcome(r) == GoalOutcome::kFalsePositive ? "success" : "failure";
    marked.push_back(std::move(m));
  }
  SweepSensitivity out = sweep_sensitivity(sweep, marked, permutations);
  out.outcome = "a false goal";
  out.key = "false_goal_sensitivity";
  return out;
}

std::string sensitivity_measure(const SweepSensitivity& s) {
  return fmt::format(
      "mutual information I(success; bin) in bits between a trial's success and the bin of the "
      "parameter's value (the bins of 'success': grid values, or up to 8 bins of equal counts), "
      "the plug-in estimate from their contingency table (Cover & Thomas, Elements of "
      "Information Theory, 2nd ed., ch. 2); share_of_outcome_entropy = I / H(success); "
      "permutation_p = (1 + shuffles with I as large) / (1 + {}) over {} shuffles of the "
      "outcomes with a fixed seed (Phipson & Smyth 2010), permutation_mean_bits their mean I "
      "(what a parameter with no effect shows); p >= {} is no evidence of a dependence; ranked "
      "by I, largest first",
      s.permutations, s.permutations, kSensitivityAlpha);
}

json::Json sensitivity_json(const SweepSensitivity& s) {
  json::Json ranking = json::Json::array();
  for (std::size_t r = 0; r < s.ranking.size(); ++r) {
    const ParameterSensitivity& p = s.ranking[r];
    json::Json q;
    q["rank"] = r + 1;
    q["name"] = p.name;
    q["unit"] = p.unit;
    q["mutual_information_bits"] = json::number(p.mutual_information_bits);
    q["share_of_outcome_entropy"] = json::number(p.share_of_outcome_entropy);
    q["permutation_p"] = json::number(p.permutation_p);
    q["permutation_mean_bits"] = json::number(p.permutation_mean_bits);
    q["evidence"] = std::string(evidence_name(p.evidence));
    json::Json& bins = q["bins"] = json::Json::array();
    for (const SuccessBin& b : p.bins) bins.push_back(sensitivity_bin_json(b));
    ranking.push_back(std::move(q));
  }
  return ranking;
}

std::vector<std::string> sensitivity_lines(const SweepSensitivity& s, std::size_t top) {
  std::vector<std::string> lines;
  if (!s.outcome_varied() || s.ranking.empty() || top == 0) return lines;
  lines.push_back(fmt::format(
      "{}: mutual information of {} with each parameter's bins, of H = {:.3f} bits; p by {} "
      "shuffles (summary.json's {}):",
      s.outcome == "success" ? "sensitivity" : "false goals", s.outcome, s.outcome_entropy_bits,
      s.permutations, s.key));
  // The words of the bins where it went wrong and right: of success, the worst (lowest rate) and
  // the best; of false goals, the most (highest rate) and the fewest.
  const bool of_success = s.outcome == "success";
  const std::string wrong_word = of_success ? "worst " : "most ";
  const std::string right_word = of_success ? "best " : "fewest ";
  const std::size_t shown = std::min(top, s.ranking.size());
  std::size_t width = 0;
  for (std::size_t r = 0; r < shown; ++r) width = std::max(width, s.ranking[r].name.size());
  for (std::size_t r = 0; r < shown; ++r) {
    const ParameterSensitivity& p = s.ranking[r];
    std::vector<const SuccessBin*> bins;  // those with trials
    for (const SuccessBin& b : p.bins)
      if (b.trials > 0) bins.push_back(&b);
    std::string rates;
    if (!bins.empty()) {
      const auto rate = [](const SuccessBin* b) { return share_of(b->successes, b->trials); };
      const auto by_rate = [&](auto* a, auto* b) { return rate(a) < rate(b); };
      const SuccessBin* lowest = *std::min_element(bins.begin(), bins.end(), by_rate);
      const SuccessBin* highest = *std::max_element(bins.begin(), bins.end(), by_rate);
      const SuccessBin* wrong = of_success ? lowest : highest;
      const SuccessBin* right = of_success ? highest : lowest;
      if (p.numeric) {
        // Its ends, and where it went wrong between them, else where it went right (a window).
        rates = "; " + bin_rate(p, *bins.front());
        if (bins.size() > 1) rates += ", " + bin_rate(p, *bins.back());
        const auto inside = [&](const SuccessBin* b) {
          return b != bins.front() && b != bins.back() && rate(b) != rate(bins.front()) &&
                 rate(b) != rate(bins.back());
        };
        if (inside(wrong))
          rates += ", " + wrong_word + bin_rate(p, *wrong);
        else if (inside(right))
          rates += ", " + right_word + bin_rate(p, *right);
      } else {
        rates = "; " + right_word + bin_rate(p, *right) + ", " + wrong_word + bin_rate(p, *wrong);
      }
    }
    lines.push_back(fmt::format("  {}. {:<{}}  {:.3f} bits ({:.0f} % of H), {}{}", r + 1, p.name,
                                width, p.mutual_information_bits,
                                100.0 * p.share_of_outcome_entropy, p_text(p), rates));
  }
  if (s.ranking.size() > shown)
    lines.push_back(fmt::format("  ({} more in summary.json)", s.ranking.size() - shown));
  return lines;
}

std::string write_sensitivity_plot(const SweepDefinition& sweep, const SweepSensitivity& s,
                                   const std::string& out_dir, const std::string& program,
                                   std::size_t top) {
  namespace fs = std::filesystem;
  const std::size_t panels = std::min(top, s.ranking.size());
  if (panels == 0) return "";
  const report::gnuplot::Terminal terminal = report::gnuplot::find_terminal(program);
  const fs::path out(out_dir);
  fs::create_directories(out);
  // One block per panel (gnuplot's `index`): x (a categorical grid: the value's position),
  // rate, Wilson interval (%), trials, successes/trials, label.
  std::string data;
  std::string script =
      fmt::format("set terminal {} size {},520 {}\n", terminal.name, 120 + 460 * panels,
                  terminal.name == "pngcairo" ? "font 'Sans,10'" : "");
  script += "set termoption noenhanced\nset output 'sensitivity.png'\n";
  script += fmt::format(
      "set multiplot layout 1,{} title {}\n", panels,
      report::gnuplot::quoted(fmt::format(
          "{}: success rate against the {} parameter{} it depends on most ({}/{} succeeded, 95 % "
          "Wilson intervals)",
          sweep.name, panels == 1 ? "one" : std::to_string(panels), panels == 1 ? "" : "s",
          s.successes, s.trials)));
  script += "set ylabel 'success rate (%)'\nset yrange [0:110]\nset grid\n";
  script += "set offsets graph 0.08, graph 0.08, 0, 0\n";
  for (std::size_t r = 0; r < panels; ++r) {
    const ParameterSensitivity& p = s.ranking[r];
    data += fmt::format("# {}. {}\n", r + 1, p.name);
    for (std::size_t k = 0; k < p.bins.size(); ++k) {
      const SuccessBin& b = p.bins[k];
      data +=
          fmt::format("{:.9g} {:.6g} {:.6g} {:.6g} {} \"{}/{}\" {}\n",
                      p.numeric ? b.centre : static_cast<double>(k),
                      100.0 * share_of(b.successes, b.trials), 100.0 * b.wilson.low,
                      100.0 * b.wilson.high, b.trials, b.successes, b.trials, data_label(b.label));
    }
    data += "\n\n";
    const std::string measure =
        p.evidence == SensitivityEvidence::kOutcomeDidNotVary
            ? std::string("the outcome did not vary")
            : fmt::format("{:.3f} bits, {}", p.mutual_information_bits, p_text(p));
    script +=
        fmt::format("set title {}\n",
                    report::gnuplot::quoted(fmt::format("{}. {}: {}", r + 1, p.name, measure)));
    script += fmt::format("set xlabel {}\n",
                          report::gnuplot::quoted(p.numeric && !p.unit.empty()
                                                      ? fmt::format("{} ({})", p.name, p.unit)
                                                      : p.name));
    script += "set xtics autofreq\n";
    script += fmt::format(
        "plot {f} index {i} using 1:2:3:4{tics} with yerrorbars pt 7 ps 1.0 lc rgb '#1f77b4' "
        "notitle, \\\n     {f} index {i} using 1:2 with lines lc rgb '#1f77b4' notitle, \\\n"
        "     {f} index {i} using 1:(104):6 with labels font ',8' tc rgb '#505050' notitle\n",
        fmt::arg("f", report::gnuplot::quoted("sensitivity.dat")), fmt::arg("i", r),
        fmt::arg("tics", p.numeric ? "" : ":xticlabels(7)"));
  }
  script += "unset multiplot\n";
  std::ofstream(out / "sensitivity.dat") << data;
  std::ofstream(out / "sensitivity.gp") << script;
  report::gnuplot::draw(program, out, "sensitivity.gp", out / "sensitivity.png");
  return (out / "sensitivity.png").string();
}

}  // namespace smp::montecarlo
