#include "smp/files/file_snapshot.h"

#include "smp/files/read_file.h"

namespace smp::files {

const std::string& FileSnapshot::text(const std::string& path, std::uintmax_t max_bytes,
                                      std::string_view what) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = texts_.find(path);
  if (it != texts_.end()) return it->second;
  return texts_.emplace(path, read_regular_file(path, max_bytes, what)).first->second;
}

const std::string* FileSnapshot::kept(const std::string& path) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = texts_.find(path);
  return it == texts_.end() ? nullptr : &it->second;
}

}  // namespace smp::files
