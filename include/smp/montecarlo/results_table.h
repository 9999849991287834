#pragma once
// A sweep's results.csv read back (sweep_report.h writes it): the header's column names and every
// row's cells, CSV quoting undone, for `smp sweep rerun`.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace smp::montecarlo {

struct ResultsTable {
  std::vector<std::string> columns;            // the header's names, file order
  std::vector<std::vector<std::string>> rows;  // as many cells as columns each
  std::vector<std::size_t> row_lines;          // the file's line each row starts on (1-based)

  int index(std::string_view column) const noexcept;  // -1: no such column
  // The row whose `trial` cell is `trial`; nothing when there is none (or no trial column).
  std::optional<std::size_t> find_trial(std::size_t trial) const;
  // "0-499", "0-3, 5, 7-9": the trial numbers the rows hold, in runs; "none" for no rows.
  std::string trial_ranges() const;
};

// `name` stands for the file in messages.
// @throw std::runtime_error "NAME:LINE: ..." for an unclosed quote, a row whose cell count is
// not the header's, an empty text.
ResultsTable parse_results_csv(std::string_view text, const std::string& name);

// The most bytes a results.csv may have: about a million rows of ~1 kB.
inline constexpr std::uintmax_t kMaxResultsCsvBytes = std::uintmax_t{1} << 30;
// The results.csv at `path`, read through the one bounded reader and parsed (what `smp sweep
// rerun` and `smp sweep compare` read). @throw files::ReadError (not a regular file, too large,
// unreadable) or what parse_results_csv throws.
ResultsTable read_results_csv(const std::string& path);

}  // namespace smp::montecarlo
