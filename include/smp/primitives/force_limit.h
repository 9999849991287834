#pragma once
// ForceLimit: the force on the tool (Signals::wrench, tool frame), its norm or its component
// along a direction in `frame`; raises `limit` when it reaches the limit (see threshold_base.h).
#include "smp/primitives/threshold_base.h"

namespace smp {

struct ForceLimitParams {
  double limit = 10.0;            // N, kLimit when the measured force reaches it
  Vec3 direction = Vec3::Zero();  // 1, zero: |f|; else the component along it
  Frame frame = Frame::kTool;     // frame of direction (the current tool orientation)
};

class ForceLimit final : public ThresholdBase<ForceLimit, ForceLimitParams> {
 public:
  static constexpr auto kSensing = std::to_array<SensingInfo>({{"value", Quantity::kForce}});
  static TypeDescription<Params> description();

  explicit ForceLimit(const Params& p);  // @throw ParamError on an invalid parameter

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

 private:
  Vec3 unit_;  // direction / |direction| in p_.frame, or zero
};

}  // namespace smp
