#pragma once
// What the smp commands share: their default output folders, how they print a file's
// diagnostics and their own errors, how they read --set and how they write an output file.
#include <CLI/CLI.hpp>
#include <csignal>
#include <optional>
#include <string>
#include <vector>

#include "smp/diagnostics/diagnostics.h"
#include "smp/montecarlo/out_folder.h"
#include "smp/skill/overrides.h"
#include "smp/trace/summary.h"
#include "smp/trace/trace_reader.h"
#include "smp/trace/trace_recorder.h"

namespace smp::cli {

// runs/<name>-<timestamp>, or runs/<timestamp> for an empty name (the library's, smp.tune's too).
using montecarlo::default_out_folder;

// Prints every message on stderr, one a line; true when one is an error.
bool print_diagnostics(const Diagnostics& d);

// "smp COMMAND: error: MESSAGE" and "smp COMMAND: warning: MESSAGE" on stderr.
void print_error(const char* command, const std::string& message);
void print_warning(const char* command, const std::string& message);
// The warning for a trace whose last row was cut (Trace::last_row_cut): a run killed mid-write.
void warn_if_last_row_cut(const char* command, const Trace& trace);

// After a run (in the cell or on a robot), its trace stopped: the summary's reason names the
// signal that interrupted it and gets the trace's counts; lost records are warned of. False, with
// the error printed, when the trace could not be written (nothing more may be written then: the
// trace holds whole rows only, and says how many).
bool finish_trace(const char* command, const TraceRecorder& trace, const std::string& trace_path,
                  RunSummary& summary);

// Option checks whose messages say what is wanted (CLI11's own print the type's limits):
// a whole number in [low, high] ("-j 0": "--jobs: '0' is not a whole number from 1 to 1024"),
// and a time in seconds, finite and > 0 ("--max-time nan"). CLI11 puts the option first.
CLI::Validator whole_number(long long low, long long high);
CLI::Validator positive_seconds();

// The --set values, parsed; nothing (after printing the error) when one is not name=value.
std::optional<std::vector<skill::Override>> parse_sets(const char* command,
                                                       const std::vector<std::string>& sets);

// Exit codes of every command (README, docs/cli.md).
inline constexpr int kExitSuccess = 0;      // the skill succeeded, every trial ran, identical
inline constexpr int kExitFailure = 1;      // the skill failed, a trial failed to run, differs
inline constexpr int kExitBadInput = 2;     // refused before running: a bad file or option
inline constexpr int kExitWriteFailed = 3;  // an output could not be written (a full disk)

// Writes the whole text into the file, or nothing (files::write_file_atomically).
// @throw files::WriteError naming the file and the reason.
void write_file(const std::string& path, const std::string& text);

// Catches SIGINT and SIGTERM while it lives, into signal() (0 until one comes); the previous
// handlers come back after it. One at a time.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  static const volatile std::sig_atomic_t* flag() noexcept;  // the signal number, 0: none
  static int signal() noexcept { return *flag(); }

 private:
  using Handler = void (*)(int);
  Handler old_int_, old_term_;
};

}  // namespace smp::cli
