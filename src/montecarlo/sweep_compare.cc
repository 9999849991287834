#include "smp/montecarlo/sweep_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace smp::montecarlo {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The columns every results.csv has (sweep_report.h), between which the drawn values stand:
// trial, seed, <values...>, result, ...
const char* const kNeeded[] = {"trial", "seed",        "result",      "final_state",
                               "goal",  "goal_time_s", "peak_force_n"};

double number_or_nan(const std::string& cell) {
  double x = kNan;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
  return (error == std::errc() && end == cell.data() + cell.size()) ? x : kNan;
}

// The drawn-value columns: after seed, before result.
std::vector<std::string> value_columns(const ResultsTable& t) {
  const int seed = t.index("seed"), result = t.index("result");
  return {t.columns.begin() + seed + 1, t.columns.begin() + result};
}

void check_columns(const ResultsTable& t, const std::string& name) {
  for (const char* c : kNeeded)
    if (t.index(c) < 0) throw std::runtime_error(fmt::format("{}: no {} column", name, c));
  if (t.index("result") < t.index("seed"))
    throw std::runtime_error(fmt::format("{}: the result column is before the seed", name));
}

struct Row {
  const std::vector<std::string>* cells;
  const ResultsTable* table;
  const std::string& cell(const char* column) const {
    return (*cells)[static_cast<std::size_t>(table->index(column))];
  }
  bool succeeded() const { return cell("result") == "success"; }
  bool ran() const { return cell("result") != "error"; }
};

ComparedRun figures_of(const std::string& name, const std::vector<Row>& rows) {
  ComparedRun r;
  r.name = name;
  std::vector<double> goal_times, peaks;
  for (const Row& row : rows) {
    r.successes += row.succeeded();
    r.false_goals += row.cell("goal") == "fp";
    r.errors += !row.ran();
    const double t = number_or_nan(row.cell("goal_time_s"));
    if (!std::isnan(t)) goal_times.push_back(t);
    const double f = number_or_nan(row.cell("peak_force_n"));
    if (row.ran() && !std::isnan(f)) peaks.push_back(f);
  }
  r.success = wilson_interval(r.successes, rows.size());
  r.goal_time_median = quantile(goal_times, 0.5);
  r.goal_time_p95 = quantile(goal_times, 0.95);
  r.peak_force_median = quantile(peaks, 0.5);
  r.peak_force_max = peaks.empty() ? kNan : *std::max_element(peaks.begin(), peaks.end());
  return r;
}

std::vector<double> column_numbers(const std::vector<Row>& rows, const char* column) {
  std::vector<double> x;
  for (const Row& row : rows)
    if (row.ran()) x.push_back(number_or_nan(row.cell(column)));  // NaN: none (KS leaves it out)
  return x;
}

std::string percent(std::size_t k, std::size_t n) {
  return n == 0 ? "-"
                : fmt::format("{:.1f} %", 100.0 * static_cast<double>(k) / static_cast<double>(n));
}

std::string number_text(double x, const char* format) {
  return std::isnan(x) ? "-" : fmt::format(fmt::runtime(format), x);
}

}  // namespace

bool SweepComparison::indistinguishable(double alpha) const {
  return success_p >= alpha && goal_time.p_value >= alpha && peak_force.p_value >= alpha;
}

SweepComparison compare_runs(const ResultsTable& reference, const std::string& reference_name,
                             const ResultsTable& other, const std::string& other_name) {
  check_columns(reference, reference_name);
  check_columns(other, other_name);
  // Both must hold the same trials, each with its seed.
  std::map<std::string, std::size_t> other_rows;  // by trial cell
  for (std::size_t i = 0; i < other.rows.size(); ++i)
    other_rows[other.rows[i][static_cast<std::size_t>(other.index("trial"))]] = i;
  if (other_rows.size() != other.rows.size())
    throw std::runtime_error(fmt::format("{}: a trial appears twice", other_name));
  if (reference.rows.size() != other.rows.size())
    throw std::runtime_error(
        fmt::format("{} holds trials {}, {} holds {}: not runs of the same "
                    "trials",
                    reference_name, reference.trial_ranges(), other_name, other.trial_ranges()));
  SweepComparison c;
  const std::vector<std::string> ref_values = value_columns(reference);
  const std::vector<std::string> other_values = value_columns(other);
  for (const std::string& n : ref_values)
    if (std::find(other_values.begin(), other_values.end(), n) == other_values.end())
      c.differing_columns.push_back(n + fmt::format(" (only in {})", reference_name));
  for (const std::string& n : other_values)
    if (std::find(ref_values.begin(), ref_values.end(), n) == ref_values.end())
      c.differing_columns.push_back(n + fmt::format(" (only in {})", other_name));
  std::vector<std::string> differing;  // shared value columns with another cell in some trial
  std::vector<Row> a, b;
  for (std::size_t i = 0; i < reference.rows.size(); ++i) {
    const Row x{&reference.rows[i], &reference};
    const auto found = other_rows.find(x.cell("trial"));
    if (found == other_rows.end())
      throw std::runtime_error(fmt::format("{} has trial {}, {} has not (it holds {})",
                                           reference_name, x.cell("trial"), other_name,
                                           other.trial_ranges()));
    const Row y{&other.rows[found->second], &other};
    if (x.cell("seed") != y.cell("seed"))
      throw std::runtime_error(
          fmt::format("trial {} has seed {} in {} and {} in {}: not runs of "
                      "the same trials",
                      x.cell("trial"), x.cell("seed"), reference_name, y.cell("seed"), other_name));
    for (const std::string& n : ref_values) {
      if (other.index(n) < 0 || std::find(differing.begin(), differing.end(), n) != differing.end())
        continue;
      if (x.cell(n.c_str()) != y.cell(n.c_str())) differing.push_back(n);
    }
    a.push_back(x);
    b.push_back(y);
  }
  c.differing_columns.insert(c.differing_columns.begin(), differing.begin(), differing.end());
  c.trials = a.size();
  c.reference = figures_of(reference_name, a);
  c.other = figures_of(other_name, b);
  std::vector<double> differences;  // s, |goal time difference| where both have a goal
  for (std::size_t i = 0; i < a.size(); ++i) {
    c.same_outcome += a[i].cell("result") == b[i].cell("result") &&
                      a[i].cell("final_state") == b[i].cell("final_state");
    c.only_reference_succeeded += a[i].succeeded() && !b[i].succeeded();
    c.only_other_succeeded += !a[i].succeeded() && b[i].succeeded();
    const double ta = number_or_nan(a[i].cell("goal_time_s"));
    const double tb = number_or_nan(b[i].cell("goal_time_s"));
    if (!std::isnan(ta) && !std::isnan(tb)) differences.push_back(std::abs(ta - tb));
  }
  c.success_p = mcnemar_exact(c.only_reference_succeeded, c.only_other_succeeded);
  c.goal_time =
      kolmogorov_smirnov(column_numbers(a, "goal_time_s"), column_numbers(b, "goal_time_s"));
  c.peak_force =
      kolmogorov_smirnov(column_numbers(a, "peak_force_n"), column_numbers(b, "peak_force_n"));
  c.goal_time_difference_p95 = quantile(differences, 0.95);
  return c;
}

std::string comparison_markdown(const std::vector<SweepComparison>& comparisons) {
  std::string out =
      "| run | success (95 % interval) | false goals | goal time median / p95 | peak force "
      "median / max | same outcome | success differs (McNemar p) | goal times differ (KS D, p) "
      "| peak forces differ (KS D, p) | goal time difference p95 | verdict at 5 % |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto run_cells = [](const ComparedRun& r, std::size_t n) {
    return fmt::format(
        "| {} | {}/{} ({:.1f}-{:.1f} %) | {} | {} / {} s | {} / {} N ", r.name, r.successes, n,
        100.0 * r.success.low, 100.0 * r.success.high, r.false_goals,
        number_text(r.goal_time_median, "{:.2f}"), number_text(r.goal_time_p95, "{:.2f}"),
        number_text(r.peak_force_median, "{:.1f}"), number_text(r.peak_force_max, "{:.1f}"));
  };
  if (comparisons.empty()) return out;
  const SweepComparison& first = comparisons.front();
  out += run_cells(first.reference, first.trials) + "| (reference) | | | | | |\n";
  for (const SweepComparison& c : comparisons) {
    out += run_cells(c.other, c.trials);
    out += fmt::format(
        "| {} | {} vs {}: p = {:.3g} | D = {:.3f}, p = {:.3g} | D = {:.3f}, p = {:.3g} | {} s | "
        "{} |\n",
        percent(c.same_outcome, c.trials), c.only_reference_succeeded, c.only_other_succeeded,
        c.success_p, c.goal_time.statistic, c.goal_time.p_value, c.peak_force.statistic,
        c.peak_force.p_value, number_text(c.goal_time_difference_p95, "{:.2f}"),
        c.indistinguishable() ? "same" : "differs");
  }
  return out;
}

}  // namespace smp::montecarlo
