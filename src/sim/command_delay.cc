#include "smp/sim/command_delay.h"

#include <cmath>
#include <stdexcept>

namespace smp::sim {

CommandDelay::CommandDelay(double delay, double timestep) : delay_(delay) {
  if (!(delay >= 0.0) || !std::isfinite(delay))
    throw std::invalid_argument("CommandDelay: the delay must be a finite time >= 0 s");
  if (!(timestep > 0.0) || !std::isfinite(timestep))
    throw std::invalid_argument("CommandDelay: the timestep must be a finite time > 0 s");
  tolerance_ = 1e-3 * timestep;
  // In flight at once: the writes of the last delay / timestep steps, the one due, one more.
  ring_.resize(static_cast<std::size_t>(std::ceil(delay / timestep)) + 2);
}

void CommandDelay::push(double t, const Twist& v) noexcept {
  if (size_ > 0) {
    Written& last = ring_[(head_ + size_ - 1) % ring_.size()];
    if (std::abs(t - last.t) <= tolerance_) {
      last.v = v;
      return;
    }
  }
  if (size_ == ring_.size()) {  // writes faster than the steps: the oldest is due anyway
    current_ = ring_[head_].v;
    head_ = (head_ + 1) % ring_.size();
    --size_;
  }
  ring_[(head_ + size_) % ring_.size()] = Written{t, v};
  ++size_;
}

const Twist& CommandDelay::due(double t) noexcept {
  while (size_ > 0 && ring_[head_].t + delay_ <= t + tolerance_) {
    current_ = ring_[head_].v;
    head_ = (head_ + 1) % ring_.size();
    --size_;
  }
  return current_;
}

}  // namespace smp::sim
