#pragma once
// Timeout: time since activation, elapsed = Signals::t - t(reset). kTimeout is raised in the
// first step with elapsed >= duration - 1e-3 dt (the slack absorbs rounding of the cycle clock
// only). When reset() and the first step share a cycle, that is the step duration/dt periods
// after it. Inputs = {}: it reads the cycle clock, not a sensor (see threshold_base.h).
#include "smp/primitives/threshold_base.h"

namespace smp {

struct TimeoutParams {
  double duration = 1.0;  // s, kTimeout when this long has elapsed since activation
};

class Timeout final : public ThresholdBase<Timeout, TimeoutParams> {
 public:
  static constexpr auto kSensing = std::to_array<SensingInfo>({{"elapsed", Quantity::kTime}});
  static TypeDescription<Params> description();

  explicit Timeout(const Params& p) : ThresholdBase(p) {}  // @throw ParamError

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

 private:
  double t0_ = 0.0;  // s, run-time: activation time
};

}  // namespace smp
