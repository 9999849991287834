#include "smp/ursim/rtde_shaper.h"

#include <cmath>

namespace smp::ursim {

RtdeShaper::RtdeShaper() : history_(kHistory), history_cycle_(kHistory, 0) {}

const ControllerState* RtdeShaper::shape(std::uint64_t cycle, const ControllerState& now,
                                         const RtdeImpairment& impairment) noexcept {
  const std::size_t slot = cycle % kHistory;
  history_[slot] = now;
  history_cycle_[slot] = cycle;
  const double t = now.timestamp;
  const double half = 0.5 * kControllerPeriod;  // s: a controller time is a whole period
  if (t >= impairment.drop_from - half && t < impairment.drop_until - half) return nullptr;
  if (t >= impairment.repeat_from - half && t < impairment.repeat_until - half) {
    if (!holding_) {
      held_ = now;
      holding_ = true;
    }
    return &held_;
  }
  holding_ = false;
  if (t >= impairment.delay_from - half) {
    const auto late = static_cast<std::uint64_t>(std::lround(impairment.delay / kControllerPeriod));
    if (late == 0) return &history_[slot];
    if (late >= kHistory || cycle < late) return nullptr;
    const double resume = impairment.delay_from + static_cast<double>(late) * kControllerPeriod;
    if (t < resume - half) return nullptr;  // the gap while the first late package travels
    const std::size_t from = (cycle - late) % kHistory;
    return history_cycle_[from] == cycle - late ? &history_[from] : nullptr;
  }
  return &history_[slot];
}

}  // namespace smp::ursim
