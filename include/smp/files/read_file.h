#pragma once
// Reading an input file with a bound: only a regular file (a folder, a device such as /dev/zero,
// a pipe or a socket is refused before a byte is read), of at most max_bytes, read whole.
// Every reader of the project's inputs (skill, world, sweep files, traces) goes through here.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace smp::files {

// Thrown when a file cannot be read or is not what was asked for; what() is "PATH: reason".
class ReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole content of the regular file at path. `what` names the file in messages ("a trace",
// "a world file"). @throw ReadError "PATH: is a directory, not a trace", "PATH: is a character
// device, not a trace", "PATH: 10500575 bytes, more than the 1048576 bytes a world file may
// have", "PATH: cannot read it (No such file or directory)".
std::string read_regular_file(const std::string& path, std::uintmax_t max_bytes,
                              std::string_view what);

// read_regular_file's checks without the read, for a file another library will open (an MJCF
// part's meshes): its size in bytes. @throw ReadError as read_regular_file.
std::uintmax_t check_regular_file(const std::string& path, std::uintmax_t max_bytes,
                                  std::string_view what);

}  // namespace smp::files
