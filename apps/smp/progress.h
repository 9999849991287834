#pragma once
// The progress line of `smp sweep` on stderr: redrawn in place on a terminal, every 10 % in a
// log; trials done, success rate, trials per minute and the time left.
#include <chrono>
#include <cstddef>
#include <mutex>

namespace smp::cli {

class Progress {
 public:
  Progress(std::size_t total, bool quiet);
  void done(bool success);  // one trial ended (any thread)
  double seconds() const;   // s of wall-clock time since the start

 private:
  std::mutex mutex_;
  std::size_t total_, done_ = 0, successes_ = 0;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace smp::cli
