#pragma once
// TorqueLimit: the torque on the tool about the tool point (Signals::wrench, tool frame), its
// norm or its component along a direction in `frame`; raises `limit` when it reaches the limit
// (see threshold_base.h).
#include "smp/primitives/threshold_base.h"

namespace smp {

struct TorqueLimitParams {
  double limit = 1.0;             // N m, kLimit when the measured torque reaches it
  Vec3 direction = Vec3::Zero();  // 1, zero: |tau|; else the component along it
  Frame frame = Frame::kTool;     // frame of direction (the current tool orientation)
};

class TorqueLimit final : public ThresholdBase<TorqueLimit, TorqueLimitParams> {
 public:
  static constexpr auto kSensing = std::to_array<SensingInfo>({{"value", Quantity::kTorque}});
  static TypeDescription<Params> description();

  explicit TorqueLimit(const Params& p);  // @throw ParamError on an invalid parameter

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

 private:
  Vec3 unit_;  // direction / |direction| in p_.frame, or zero
};

}  // namespace smp
