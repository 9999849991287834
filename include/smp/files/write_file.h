#pragma once
// Writing an output file whole or not at all: the text goes to a temporary file beside the
// target, is flushed and fsync'ed, then renamed over the target, so a reader sees the old file
// or the whole new one, never a cut one, and a full disk leaves no empty or partial file.
#include <stdexcept>
#include <string>
#include <string_view>

namespace smp::files {

// Thrown when an output cannot be written; what() names the file and the system's reason:
// "runs/x/summary.json: cannot write it (No space left on device)".
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Replaces the file at path with text, atomically (temporary file, fsync, rename; the folder
// must exist). @throw WriteError; the temporary file is removed and the target left as it was.
void write_file_atomically(const std::string& path, std::string_view text);

// "PATH: cannot write it (REASON)" for errno value `error`.
std::string write_error_text(const std::string& path, int error);

}  // namespace smp::files
