#pragma once
// Whether the controller follows the commands it is sent: its target TCP speed (RTDE
// target_TCP_speed, base axes) against the last few commands sent, each scaled by the
// controller's speed_scaling. A controller whose program stopped reading the reverse socket
// accepts every write (the socket's buffer takes minutes of them) and goes on with the last
// command it read: only this shows it. The target is one of the recent commands within
// 2 mm/s + 5 % (0.02 rad/s + 5 %) where the controller follows (speedl's ramp of 40 m/s^2 takes
// the driver's 10 m/s^2 steps within a cycle). Real-time: fixed size, no allocation.
#include <array>
#include <cstdint>

namespace smp::ur {

class CommandEcho {
 public:
  static constexpr int kHistory = 6;  // commands looked back at: the controller's latency

  void sent(const std::array<double, 6>& xd_base) noexcept;  // m/s, rad/s: a command sent
  // The controller's target now (m/s, rad/s, base axes) and its speed scaling (0-1): whether it
  // is one of the recent commands; unfollowed() counts the checks in a row that it is not.
  bool check(const std::array<double, 6>& target_base, double speed_scaling) noexcept;
  int unfollowed() const noexcept { return unfollowed_; }

 private:
  std::array<std::array<double, 6>, kHistory> sent_{};  // newest at next_ - 1
  int next_ = 0;
  int unfollowed_ = 0;
};

}  // namespace smp::ur
