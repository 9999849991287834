#pragma once
// Messages about a skill (or world) file, each at a place in it: "FILE:LINE:COLUMN: error: ...".
// Setup-phase only (strings and allocation are fine here).
#include <string>
#include <vector>

namespace smp {

struct Location {
  std::string file;  // as the user named it
  int line = 0;      // 1-based; 0 = the whole file
  int column = 0;    // 1-based
};

enum class Severity { kError, kWarning };

struct Diagnostic {
  Severity severity = Severity::kError;
  Location where;
  std::string message;
  std::string text() const;  // "file:3:7: error: message"
};

class Diagnostics {
 public:
  void error(const Location& at, std::string message);
  void warning(const Location& at, std::string message);

  bool has_errors() const noexcept { return errors_ > 0; }
  int error_count() const noexcept { return errors_; }
  const std::vector<Diagnostic>& all() const noexcept { return items_; }
  std::string text() const;  // every message, one per line, in the order found

 private:
  std::vector<Diagnostic> items_;
  int errors_ = 0;
};

// "did you mean": the candidates closest to `word` (edit distance), best first, at most 3, none
// farther than about a third of the word. Empty when nothing is close.
std::vector<std::string> closest(const std::string& word, const std::vector<std::string>& candidates);
// "; did you mean 'x'?" or "; did you mean 'x' or 'y'?" or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
// "'a', 'b' or 'c'"
std::string one_of(const std::vector<std::string>& choices);

}  // namespace smp
