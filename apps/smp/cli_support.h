#pragma once
// What the smp commands share: their default output folders, how they print a file's
// diagnostics and their own errors, how they read --set and how they write an output file.
#include <csignal>
#include <optional>
#include <string>
#include <vector>

#include "smp/skill/diagnostics.h"
#include "smp/skill/overrides.h"

namespace smp::cli {

// runs/<name>-<timestamp>, or runs/<timestamp> for an empty name (local time, %Y%m%d-%H%M%S).
std::string default_out_folder(const std::string& name = "");

// Prints every message on stderr, one a line; true when one is an error.
bool print_diagnostics(const Diagnostics& d);

// "smp COMMAND: error: MESSAGE" and "smp COMMAND: warning: MESSAGE" on stderr.
void print_error(const char* command, const std::string& message);
void print_warning(const char* command, const std::string& message);

// The --set values, parsed; nothing (after printing the error) when one is not name=value.
std::optional<std::vector<Override>> parse_sets(const char* command,
                                                const std::vector<std::string>& sets);

// Writes the whole text into the file. @throw std::runtime_error when it cannot.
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
