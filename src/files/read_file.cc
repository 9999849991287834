#include "smp/files/read_file.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace smp::files {
namespace {

// What a path that is not a regular file names, in words.
const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a pipe";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

ReadError too_large(const std::string& path, std::uintmax_t bytes, std::string_view at_least,
                    std::uintmax_t max_bytes, std::string_view what) {
  return ReadError(fmt::format("{}: {}{} bytes, more than the {} bytes {} may have", path, at_least,
                               bytes, max_bytes, what));
}

}  // namespace

std::uintmax_t check_regular_file(const std::string& path, std::uintmax_t max_bytes,
                                  std::string_view what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw ReadError(fmt::format("{}: cannot read it ({})", path, std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) throw ReadError(fmt::format("{}: is {}, not {}", path, kind_of(st.st_mode), what));
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes) throw too_large(path, size, "", max_bytes, what);
  return size;
}

std::string read_regular_file(const std::string& path, std::uintmax_t max_bytes,
                              std::string_view what) {
  const std::uintmax_t size = check_regular_file(path, max_bytes, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReadError(fmt::format("{}: cannot read it ({})", path, std::strerror(errno)));
  // Read in blocks and stop past the bound: a file that grew since stat() is bounded too.
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  char block[65536];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    text.append(block, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) throw too_large(path, text.size(), "at least ", max_bytes, what);
  }
  if (in.bad()) throw ReadError(fmt::format("{}: cannot read it ({})", path, std::strerror(errno)));
  return text;
}

}  // namespace smp::files
