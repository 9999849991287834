#pragma once
// What an RTDE session sends of each controller cycle under the link faults the emulator
// injects (ursim/fault_plan.h): packages dropped for a while, a state repeated (its timestamp
// too) for a while, or every package late by a delay from some time on (a gap of the delay,
// then the stream that far behind). One per session, on its sender thread; the last 64 cycles'
// states are kept (a delay of up to 0.12 s), allocated once. No allocation per cycle.
#include <cstdint>
#include <limits>
#include <vector>

#include "smp/ursim/controller_state.h"

namespace smp::ursim {

// Controller time windows, s (infinite: never).
struct RtdeImpairment {
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  double drop_from = kNever, drop_until = kNever;      // no package for a state in [from, until)
  double repeat_from = kNever, repeat_until = kNever;  // the state at `from` again, until `until`
  double delay_from = kNever;                          // from then on, every package ...
  double delay = 0.0;                                  // ... this late (s)
};

class RtdeShaper {
 public:
  static constexpr std::size_t kHistory = 64;  // cycles kept: 128 ms
  RtdeShaper();

  // The state of controller cycle `cycle` (its number, Controller::wait_cycle's) has come: the
  // state to send now, or nullptr for none. The pointer is good until the next call.
  const ControllerState* shape(std::uint64_t cycle, const ControllerState& now,
                               const RtdeImpairment& impairment) noexcept;

 private:
  std::vector<ControllerState> history_;  // cycle c at c % kHistory
  std::vector<std::uint64_t> history_cycle_;
  ControllerState held_;
  bool holding_ = false;
};

}  // namespace smp::ursim
