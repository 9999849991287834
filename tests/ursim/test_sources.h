#pragma once
// StateSources for the emulator's tests.
#include <atomic>

#include "smp/ursim/controller_state.h"

namespace smp::ursim::test {

// Holds the arm still; raises a protective stop when told to.
class StillSource final : public StateSource {
 public:
  void sample(double, const ControllerInputs&, ControllerState& state) noexcept override {
    if (protective_stop.exchange(false)) {
      state.safety_mode = static_cast<std::int32_t>(SafetyMode::kProtectiveStop);
    }
    state.ft_raw_wrench = ft_raw_wrench;
    ++samples;
  }
  Vector6 ft_raw_wrench{};  // N, N m: what the flange's sensor reads (set before the controller)
  std::atomic<bool> protective_stop{false};
  std::atomic<long> samples{0};
};

}  // namespace smp::ursim::test
