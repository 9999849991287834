#include "smp/report/gnuplot.h"

#include <fmt/format.h>
#include <stdlib.h>    // mkdtemp (POSIX)
#include <sys/wait.h>  // WIFEXITED

#include <cstdio>

namespace smp::report::gnuplot {

std::string quoted(std::string_view s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string shell_quote(std::string_view s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

CommandResult run_command(const std::string& command) {
  CommandResult r;
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = ::pclose(pipe);
  r.status = (status >= 0 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  return r;
}

Terminal find_terminal(const std::string& program) {
  const CommandResult r = run_command(shell_quote(program) + " -e " + shell_quote("set terminal"));
  if (r.status == 127 || r.status == -1 || r.output.find("png") == std::string::npos) {
    throw GnuplotError(fmt::format(
        "cannot draw figures: '{}' {} (gnuplot is a dependency of the figures: install it, on "
        "Debian the package gnuplot-nox)",
        program, r.status == 127 || r.status == -1 ? "was not found" : "has no PNG terminal"));
  }
  if (r.output.find("pngcairo") != std::string::npos) return {"pngcairo", true};
  return {"png", false};
}

void draw(const std::string& program, const std::filesystem::path& work,
          const std::filesystem::path& script, const std::filesystem::path& png) {
  std::error_code ignored;
  std::filesystem::remove(png, ignored);
  const CommandResult r =
      run_command("cd " + shell_quote(work.string()) + " && " + shell_quote(program) + " " +
                  shell_quote(script.filename().string()));
  if (r.status != 0 || !std::filesystem::exists(png) || std::filesystem::file_size(png) == 0) {
    throw GnuplotError(fmt::format("gnuplot failed to draw {} (exit status {}): {}",
                                   png.filename().string(), r.status, r.output));
  }
}

WorkFolder::WorkFolder() {
  std::string pattern = (std::filesystem::temp_directory_path() / "smp_figures_XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error("cannot create a temporary folder " + pattern);
  path_ = pattern;
  owned_ = true;
}

WorkFolder::~WorkFolder() {
  std::error_code ignored;
  if (owned_) std::filesystem::remove_all(path_, ignored);
}

}  // namespace smp::report::gnuplot
