#include "cli_support.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "smp/files/write_file.h"

namespace smp::cli {
namespace {

// The signal (SIGINT, SIGTERM) that asked to stop; 0: none.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int sig) { stop_signal = sig; }

}  // namespace

bool print_diagnostics(const Diagnostics& d) {
  for (const Diagnostic& m : d.all()) fmt::print(stderr, "{}\n", m.text());
  return d.has_errors();
}

void print_error(const char* command, const std::string& message) {
  fmt::print(stderr, "smp {}: error: {}\n", command, message);
}

void print_warning(const char* command, const std::string& message) {
  fmt::print(stderr, "smp {}: warning: {}\n", command, message);
}

void warn_if_last_row_cut(const char* command, const Trace& trace) {
  if (trace.last_row_cut)
    print_warning(command, fmt::format("{}: the last row is cut (the run was killed while "
                                       "writing it) and is left out",
                                       trace.path));
}

bool finish_trace(const char* command, const TraceRecorder& trace, const std::string& trace_path,
                  RunSummary& summary) {
  const int stop_signal = StopSignals::signal();
  if (stop_signal != 0 && summary.reason == "interrupted")
    summary.reason = stop_signal == SIGINT ? "interrupted (SIGINT)" : "interrupted (SIGTERM)";
  summary.trace = RunSummary::TraceStats{trace.records(), trace.dropped()};
  if (trace.dropped() > 0) {
    print_warning(command, fmt::format("the trace lost {} of {} records (its ring was full)",
                                       trace.dropped(), trace.records()));
  }
  if (!trace.write_failed()) return true;
  print_error(command, fmt::format("{}; the trace holds the first {} of {} rows, all whole",
                                   files::write_error_text(trace_path, trace.write_error()),
                                   trace.written(), trace.records()));
  return false;
}

std::optional<std::vector<skill::Override>> parse_sets(const char* command,
                                                       const std::vector<std::string>& sets) {
  std::string bad;
  auto parsed = skill::parse_overrides(sets, &bad);
  if (!parsed) print_error(command, fmt::format("--set expects name=value, got '{}'", bad));
  return parsed;
}

void write_file(const std::string& path, const std::string& text) {
  files::write_file_atomically(path, text);
}

CLI::Validator whole_number(long long low, long long high) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        long long v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec == std::errc() && end == text.data() + text.size() && v >= low && v <= high)
          return "";
        return fmt::format("'{}' is not a whole number from {} to {}", text, low, high);
      },
      fmt::format("INT in [{}, {}]", low, high));
}

CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec == std::errc() && end == text.data() + text.size() && std::isfinite(v) && v > 0)
          return "";
        return fmt::format("'{}' is not a time in seconds above 0", text);
      },
      "SECONDS > 0");
}

StopSignals::StopSignals()
    : old_int_(std::signal(SIGINT, on_stop_signal)),
      old_term_(std::signal(SIGTERM, on_stop_signal)) {
  stop_signal = 0;
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
}

const volatile std::sig_atomic_t* StopSignals::flag() noexcept { return &stop_signal; }

}  // namespace smp::cli
