#include "smp/trace/trace_reader.h"

#include <fmt/format.h>

#include <charconv>
#include <limits>
#include <stdexcept>

#include "smp/files/read_file.h"

namespace smp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(line.substr(start));
      return cells;
    }
    cells.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void malformed(const std::string& name, std::size_t line, const std::string& what) {
  throw std::runtime_error(fmt::format("{}:{}: {}", name, line, what));
}

// A header line `smp-trace: N` (docs/trace.md) must name the format this reader reads.
void check_format(std::string_view line, const std::string& name, std::size_t line_no) {
  constexpr std::string_view key = "smp-trace:";
  if (!line.starts_with(key)) return;
  const std::string_view value = trim(line.substr(key.size()));
  int format = 0;
  const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), format);
  if (ec != std::errc() || ptr != value.data() + value.size()) {
    malformed(name, line_no, fmt::format("'smp-trace: {}': the format is a whole number", value));
  }
  if (format != kTraceFormat) {
    malformed(name, line_no,
              fmt::format("trace format {}; this smp reads format {} (docs/trace.md)", format,
                          kTraceFormat));
  }
}

}  // namespace

int Trace::index(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

const std::vector<std::string>& Trace::text_column(std::string_view name) const {
  const int i = index(name);
  if (i < 0 || !is_text_column(name))
    throw std::runtime_error(fmt::format("{}: no text column '{}'", path, name));
  return text[static_cast<std::size_t>(i)];
}

const std::vector<double>& Trace::column(std::string_view name) const {
  const int i = index(name);
  if (i < 0) throw std::runtime_error(fmt::format("{}: no column '{}'", path, name));
  return values[static_cast<std::size_t>(i)];
}

bool is_text_column(std::string_view name) noexcept {
  return name == "state" || name == "phase" || name == "events" || name == "supervisor";
}

Trace parse_trace(std::string_view text, const std::string& name, TraceRows rows) {
  Trace trace;
  trace.path = name;
  std::size_t line_no = 0, pos = 0;
  std::size_t t_col = 0, state_col = 1;  // where `t` and `state` are (after `seq` if present)
  int phase_col = -1;                    // the `phase` column, if the trace has one
  bool have_header = false;
  std::vector<std::string_view> cells;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    const bool unterminated = end == std::string_view::npos;  // the file's last line, no newline
    if (unterminated) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.size() > kMaxTraceLine) {
      malformed(name, line_no,
                fmt::format("a line of {} bytes, more than the {} a trace's line may have: not a "
                            "trace",
                            line.size(), kMaxTraceLine));
    }
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!have_header && line.starts_with('#')) {  // the rerun header (docs/trace.md)
      line.remove_prefix(line.starts_with("# ") ? 2 : 1);
      check_format(line, name, line_no);
      trace.header.emplace_back(line);
      continue;
    }
    if (!have_header) {
      cells = split(line);
      const bool seq = !cells.empty() && trim(cells[0]) == "seq";  // the ring's trace
      t_col = seq ? 1 : 0;
      state_col = t_col + 1;
      if (cells.size() < state_col + 1 || trim(cells[t_col]) != "t" ||
          trim(cells[state_col]) != "state") {
        malformed(name, line_no,
                  "not a trace: the header must begin with 'seq,t,state' or 't,state'");
      }
      for (const std::string_view c : cells) {
        const std::string column(trim(c));
        if (column.empty())
          malformed(name, line_no, fmt::format("column {} has no name", trace.columns.size() + 1));
        if (trace.index(column) >= 0)
          malformed(name, line_no, fmt::format("column '{}' appears twice", column));
        trace.columns.push_back(column);
      }
      trace.values.resize(trace.columns.size());
      trace.text.resize(trace.columns.size());
      phase_col = trace.index("phase");
      have_header = true;
      continue;
    }
    if (trim(line).empty()) continue;  // a blank line (e.g. at the end)
    const bool recorders = t_col == 1;  // a `seq` column: the recorder's trace
    if (unterminated && recorders) {    // it ends every row: a run killed mid-write
      trace.last_row_cut = true;
      break;
    }
    cells = split(line);
    if (cells.size() != trace.columns.size()) {
      malformed(name, line_no,
                fmt::format("{} cells, the header has {}", cells.size(), trace.columns.size()));
    }
    const bool settling =
        phase_col >= 0 && trim(cells[static_cast<std::size_t>(phase_col)]) == "settling";
    if (settling && rows == TraceRows::kSkill) continue;
    trace.row_lines.push_back(line_no);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string_view cell = trim(cells[i]);
      if (is_text_column(trace.columns[i])) {
        if (i == state_col) {
          if (cell.empty() && !settling) malformed(name, line_no, "empty state");
          trace.states.emplace_back(cell);
        }
        trace.text[i].emplace_back(cell);
        trace.values[i].push_back(kNaN);
        continue;
      }
      double v = kNaN;
      if (!cell.empty()) {
        const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        if (ec != std::errc() || ptr != cell.data() + cell.size()) {
          malformed(name, line_no,
                    fmt::format("column '{}': '{}' is not a number", trace.columns[i], cell));
        }
      } else if (i == t_col && !settling) {
        malformed(name, line_no, "empty time t");
      }
      trace.values[i].push_back(v);
    }
  }
  if (!have_header) throw std::runtime_error(name + ": empty file (no header)");
  return trace;
}

Trace read_trace(const std::string& path, TraceRows rows) {
  return parse_trace(files::read_regular_file(path, kMaxTraceBytes, "a trace"), path, rows);
}

}  // namespace smp
