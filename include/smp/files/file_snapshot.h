#pragma once
// The texts of input files as first read, kept: a sweep's trials all load their skill and world
// from one snapshot, so a file edited while the sweep runs changes no trial, and the digest the
// sweep records is that of the text that ran. Thread-safe (a sweep's workers share one).
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

namespace smp::files {

class FileSnapshot {
 public:
  // The text of `path` (read_regular_file(path, max_bytes, what) the first time, kept after):
  // the same text for the same path every call. @throw ReadError as read_regular_file (a read
  // that failed is not kept: the next call tries again).
  const std::string& text(const std::string& path, std::uintmax_t max_bytes, std::string_view what);

  // The kept text of `path`; nullptr if it was never read.
  const std::string* kept(const std::string& path) const;

 private:
  mutable std::mutex mutex_;                  // guards texts_
  std::map<std::string, std::string> texts_;  // by path as named (node-based: stable references)
};

}  // namespace smp::files
