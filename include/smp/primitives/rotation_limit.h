#pragma once
// RotationLimit: the angle the tool has turned from its orientation at activation
// (task_T_tool.orientation), all of it or its components about `axes` (rotation_measure.h, as
// OrientationHold measures it); raises `limit` when the angle reaches the limit (see
// threshold_base.h). axes [1, 1, 0] in the task frame measure the tilt off the task's z axis
// and leave the yaw out.
#include "smp/primitives/threshold_base.h"

namespace smp {

struct RotationLimitParams {
  double limit = 0.1;          // rad, kLimit when the measured angle reaches it
  Vec3 axes = Vec3(1, 1, 1);   // 1, which rotations are measured (1) or left out (0)
  Frame frame = Frame::kTask;  // frame of `axes`
};

class RotationLimit final : public ThresholdBase<RotationLimit, RotationLimitParams> {
 public:
  static constexpr auto kSensing = std::to_array<SensingInfo>({{"value", Quantity::kAngle}});
  static TypeDescription<Params> description();

  explicit RotationLimit(const Params& p);  // @throw ParamError on an invalid parameter

  void reset(const Signals& s) noexcept override;  // measures from the orientation it has now
  void step(const Signals& s) noexcept override;

 private:
  Quat start_ = Quat::Identity();  // run-time: task_R_tool at activation
};

}  // namespace smp
