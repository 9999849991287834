#include "progress.h"

#include <fmt/format.h>
#include <unistd.h>  // isatty

#include <algorithm>
#include <cstdio>
#include <string>

namespace smp::cli {

Progress::Progress(std::size_t total, bool quiet)
    : total_(total), quiet_(quiet), tty_(::isatty(2) != 0) {}

void Progress::done(bool success) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  successes_ += success ? 1 : 0;
  if (quiet_) return;
  const double elapsed = seconds();
  const double rate = 60.0 * static_cast<double>(done_) / std::max(elapsed, 1e-9);  // per minute
  const double eta = static_cast<double>(total_ - done_) / std::max(rate, 1e-9) * 60.0;
  const std::size_t step = std::max<std::size_t>(1, total_ / 10);
  if (!tty_ && done_ % step != 0 && done_ != total_) return;
  const int width = 30;
  const int filled = static_cast<int>(width * done_ / std::max<std::size_t>(total_, 1));
  fmt::print(stderr, "{}[{}{}] {}/{} trials, {:.1f} % success, {:.1f} trials/min, {:.0f} s left{}",
             tty_ ? "\r" : "", std::string(filled, '#'), std::string(width - filled, '.'), done_,
             total_, 100.0 * static_cast<double>(successes_) / static_cast<double>(done_), rate,
             eta, tty_ ? (done_ == total_ ? "\n" : "") : "\n");
  std::fflush(stderr);
}

double Progress::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace smp::cli
