#include "smp/montecarlo/results_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "smp/files/read_file.h"

namespace smp::montecarlo {
namespace {

// A cell's whole text as a trial number, or nothing.
std::optional<std::size_t> trial_number(const std::string& cell) {
  std::size_t n = 0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), n);
  if (error != std::errc() || end != cell.data() + cell.size() || cell.empty()) return std::nullopt;
  return n;
}

}  // namespace

int ResultsTable::index(std::string_view column) const noexcept {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == column) return static_cast<int>(i);
  return -1;
}

std::optional<std::size_t> ResultsTable::find_trial(std::size_t trial) const {
  const int c = index("trial");
  if (c < 0) return std::nullopt;
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (trial_number(rows[r][static_cast<std::size_t>(c)]) == trial) return r;
  return std::nullopt;
}

std::string ResultsTable::trial_ranges() const {
  const int c = index("trial");
  std::vector<std::size_t> trials;
  if (c >= 0)
    for (const auto& row : rows)
      if (const auto n = trial_number(row[static_cast<std::size_t>(c)])) trials.push_back(*n);
  std::sort(trials.begin(), trials.end());
  trials.erase(std::unique(trials.begin(), trials.end()), trials.end());
  if (trials.empty()) return "none";
  std::string out;
  for (std::size_t i = 0; i < trials.size();) {
    std::size_t j = i;
    while (j + 1 < trials.size() && trials[j + 1] == trials[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") +
           (j == i ? fmt::format("{}", trials[i]) : fmt::format("{}-{}", trials[i], trials[j]));
    i = j + 1;
  }
  return out;
}

ResultsTable parse_results_csv(std::string_view text, const std::string& name) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::size_t> lines;
  std::vector<std::string> record;
  std::string cell;
  std::size_t line = 1, start = 1;
  bool quoted = false, in_record = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"', ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (!in_record) start = line, in_record = true;
    if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      record.push_back(std::move(cell)), cell.clear();
    } else if (c == '\n') {
      if (!cell.empty() && cell.back() == '\r') cell.pop_back();
      record.push_back(std::move(cell)), cell.clear();
      records.push_back(std::move(record)), record.clear();
      lines.push_back(start);
      in_record = false;
      ++line;
    } else {
      cell += c;
    }
  }
  if (quoted) throw std::runtime_error(fmt::format("{}:{}: a quote is not closed", name, start));
  if (in_record) {
    record.push_back(std::move(cell));
    records.push_back(std::move(record));
    lines.push_back(start);
  }
  if (records.empty()) throw std::runtime_error(name + ": empty file, not a sweep's results");
  ResultsTable t;
  t.columns = std::move(records.front());
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() == 1 && records[r][0].empty()) continue;  // a blank line
    if (records[r].size() != t.columns.size()) {
      throw std::runtime_error(fmt::format("{}:{}: {} cells, the header has {}", name, lines[r],
                                           records[r].size(), t.columns.size()));
    }
    t.rows.push_back(std::move(records[r]));
    t.row_lines.push_back(lines[r]);
  }
  return t;
}

ResultsTable read_results_csv(const std::string& path) {
  return parse_results_csv(
      files::read_regular_file(path, kMaxResultsCsvBytes, "a sweep's results.csv"), path);
}

}  // namespace smp::montecarlo
