#pragma once
// Running gnuplot (a run-time dependency of the figures; Debian's gnuplot-nox): quoting, the PNG
// terminal it has, and drawing one script. Setup and reporting only, never in a cycle.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace smp::report {

// gnuplot missing, without a PNG terminal, or failing on a figure (not a fault of the data).
class GnuplotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace gnuplot {

// A string in a gnuplot script: single quotes take everything literally but '' for a quote.
std::string quoted(std::string_view s);
// A word for /bin/sh.
std::string shell_quote(std::string_view s);

struct CommandResult {
  int status = -1;  // the shell's exit status; 127: not found
  std::string output;
};
// Runs a shell command, its stderr joined to its stdout.
CommandResult run_command(const std::string& command);

struct Terminal {
  std::string name;  // "pngcairo" or "png"
  bool unicode;      // π and ² render
};
// The best PNG terminal of `program`. @throw GnuplotError when there is none or no program.
Terminal find_terminal(const std::string& program);

// A figure's data and script: a fresh temporary folder (mkdtemp), removed when this goes out of
// scope; or, given a folder, that folder, kept. @throw std::runtime_error if none can be made.
class WorkFolder {
 public:
  WorkFolder();
  explicit WorkFolder(const std::filesystem::path& keep) : path_(keep) {}
  ~WorkFolder();
  WorkFolder(const WorkFolder&) = delete;
  WorkFolder& operator=(const WorkFolder&) = delete;
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  bool owned_ = false;
};

// Runs `program script` inside `work` (the script names its files relative to it) and checks
// that it drew `png`. @throw GnuplotError with gnuplot's output when it did not.
void draw(const std::string& program, const std::filesystem::path& work,
          const std::filesystem::path& script, const std::filesystem::path& png);

}  // namespace gnuplot
}  // namespace smp::report
