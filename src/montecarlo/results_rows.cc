#include "smp/montecarlo/results_rows.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace smp::montecarlo {
namespace {

// A cell's whole text as a number (from_chars: the 17 digits results_csv writes read back to the
// same double); nothing when it is not one.
std::optional<double> number_of(const std::string& cell) {
  double x = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
  if (cell.empty() || error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return x;
}

std::optional<std::size_t> whole_of(const std::string& cell) {
  std::size_t n = 0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), n);
  if (cell.empty() || error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return n;
}

// Reads one row's cells by column name, each error at the row's line.
class RowReader {
 public:
  RowReader(const ResultsTable& t, std::size_t row, const std::string& name)
      : t_(t), cells_(t.rows[row]), at_(fmt::format("{}:{}", name, t.row_lines[row])) {}

  const std::string& text(const char* column) const {
    return cells_[static_cast<std::size_t>(t_.index(column))];
  }
  std::optional<double> optional_number(const char* column) const {
    const std::string& c = text(column);
    if (c.empty()) return std::nullopt;
    const auto x = number_of(c);
    if (!x) fail(fmt::format("{} '{}' is not a number", column, c));
    return x;
  }
  double number(const char* column) const { return optional_number(column).value_or(NAN); }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: {}", at_, what));
  }
  const std::vector<std::string>& cells() const { return cells_; }

 private:
  const ResultsTable& t_;
  const std::vector<std::string>& cells_;
  std::string at_;
};

TrialResult result_of(const SweepDefinition& s, const RowReader& row) {
  const auto trial = whole_of(row.text("trial"));
  if (!trial || *trial >= s.total_trials())
    row.fail(fmt::format("trial '{}' is not one of the sweep's trials 0-{}", row.text("trial"),
                         s.total_trials() - 1));
  TrialResult r;
  r.values = sample_trial(s, *trial);
  if (row.text("seed") != fmt::format("{}", r.values.seed))
    row.fail(fmt::format("trial {} has seed {}, the sweep gives it {}", *trial, row.text("seed"),
                         r.values.seed));
  for (std::size_t j = 0; j < s.parameters.size(); ++j) {
    const std::string& cell = row.cells()[2 + j];
    const double x = r.values.numbers[j];
    const bool same = std::isfinite(x) ? number_of(cell) == x : cell == r.values.texts[j];
    if (!same)
      row.fail(fmt::format("trial {} has {} = '{}', the sweep draws {}", *trial,
                           s.parameters[j].name, cell, r.values.texts[j]));
  }
  RunSummary& summary = r.summary;
  summary.seed = r.values.seed;
  const std::string& result = row.text("result");
  if (result == "error") {
    r.error = row.text("error");
    if (r.error.empty()) row.fail(fmt::format("trial {} is an error without its message", *trial));
  } else {
    summary.result = result;
    if (!row.text("error").empty())
      row.fail(fmt::format("trial {} ended {} with an error", *trial, result));
  }
  summary.final_state = row.text("final_state");
  summary.reason = row.text("reason");
  const std::string& seated = row.text("seated");
  if (seated == "1" || seated == "0") {
    summary.seated = seated == "1";
  } else if (!seated.empty()) {
    row.fail(fmt::format("seated '{}' is not 0, 1 or empty", seated));
  }
  summary.insertion_depth_m = row.optional_number("insertion_depth_m");
  summary.goal_time_s = row.optional_number("goal_time_s");
  summary.sim_time_s = row.number("sim_time_s");
  summary.peak_force_n = row.number("peak_force_n");
  const std::string goal(outcome_name(goal_outcome(r)));
  if (row.text("goal") != goal)
    row.fail(fmt::format("trial {} has goal '{}', its result and seated cells make it '{}'", *trial,
                         row.text("goal"), goal));
  return r;
}

}  // namespace

std::vector<TrialResult> trial_results_of(const SweepDefinition& s, const ResultsTable& t,
                                          const std::string& name) {
  const ResultsTable header = parse_results_csv(results_csv(s, {}), name);
  if (t.columns != header.columns)
    throw std::runtime_error(
        fmt::format("{}:1: the header is not the sweep's: {}", name, csv_line(header.columns)));
  std::vector<TrialResult> out;
  out.reserve(t.rows.size());
  for (std::size_t row = 0; row < t.rows.size(); ++row)
    out.push_back(result_of(s, RowReader(t, row, name)));
  return out;
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string& c = cells[i];
    if (i > 0) out += ',';
    if (c.find_first_of(",\"\n") == std::string::npos) {
      out += c;
      continue;
    }
    out += '"';
    for (const char ch : c) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    out += '"';
  }
  return out + "\n";
}

}  // namespace smp::montecarlo
