#include "smp/ur/command_echo.h"

#include <cmath>

namespace smp::ur {
namespace {

double norm3(const std::array<double, 6>& v, int from) noexcept {
  return std::sqrt(v[from] * v[from] + v[from + 1] * v[from + 1] + v[from + 2] * v[from + 2]);
}

}  // namespace

void CommandEcho::sent(const std::array<double, 6>& xd_base) noexcept {
  sent_[static_cast<std::size_t>(next_)] = xd_base;
  next_ = (next_ + 1) % kHistory;
}

bool CommandEcho::check(const std::array<double, 6>& target_base, double speed_scaling) noexcept {
  bool follows = false;
  for (const auto& c : sent_) {
    std::array<double, 6> d{};
    for (std::size_t i = 0; i < 6; ++i) d[i] = target_base[i] - speed_scaling * c[i];
    const double linear = norm3(d, 0), angular = norm3(d, 3);
    if (linear <= 0.002 + 0.05 * speed_scaling * norm3(c, 0) &&
        angular <= 0.02 + 0.05 * speed_scaling * norm3(c, 3))
      follows = true;
  }
  unfollowed_ = follows ? 0 : unfollowed_ + 1;
  return follows;
}

}  // namespace smp::ur
