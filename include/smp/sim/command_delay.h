#pragma once
// CommandDelay: a controller's latency between the reference twist a program writes and the
// servo acting on it (world file: servo.dead_time). A reference written at time t reaches the
// servo at t + delay; until the first one has, the servo's reference is zero. The references in
// flight are kept in a ring sized at construction: push() and due() allocate nothing.
#include <cstddef>
#include <vector>

#include "smp/spatial/twist.h"

namespace smp::sim {

class CommandDelay {
 public:
  // delay (s) >= 0; timestep (s) > 0: the physics step, the finest interval between two writes
  // that both count. @throw std::invalid_argument otherwise.
  CommandDelay(double delay, double timestep);

  // A reference written at t (s, non-decreasing); a later write at the same t replaces it.
  void push(double t, const Twist& v) noexcept;
  // The reference due at t (s, non-decreasing): the last written at or before t - delay.
  const Twist& due(double t) noexcept;

  double delay() const noexcept { return delay_; }  // s

 private:
  struct Written {
    double t = 0.0;  // s
    Twist v;
  };
  double delay_;
  double tolerance_;  // s, when two instants count as one (a thousandth of a step)
  std::vector<Written> ring_;
  std::size_t head_ = 0, size_ = 0;  // oldest in flight, and how many
  Twist current_ = Twist::Zero();    // what the servo acts on now
};

}  // namespace smp::sim
