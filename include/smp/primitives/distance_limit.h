#pragma once
// DistanceLimit: the displacement of the tool point from its position at activation
// (task_T_tool.position), its length or its component along a direction; raises `limit` when it
// reaches the limit (see threshold_base.h). A tool-frame direction is taken with the tool's
// orientation at activation and then stays fixed in the task frame, so rotating the tool does
// not change the measure.
#include "smp/primitives/threshold_base.h"

namespace smp {

struct DistanceLimitParams {
  double limit = 0.01;            // m, kLimit when the displacement reaches it
  Vec3 direction = Vec3::Zero();  // 1, zero: Euclidean distance; else the component along it
  Frame frame = Frame::kTool;     // frame of direction (tool: the orientation at activation)
};

class DistanceLimit final : public ThresholdBase<DistanceLimit, DistanceLimitParams> {
 public:
  static constexpr auto kSensing = std::to_array<SensingInfo>({{"value", Quantity::kLength}});
  static TypeDescription<Params> description();

  explicit DistanceLimit(const Params& p);  // @throw ParamError on an invalid parameter

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

 private:
  Vec3 unit_;                      // in p_.frame, or zero
  Vec3 unit_task_ = Vec3::Zero();  // run-time: unit_ in the task frame, fixed at activation
  Vec3 start_ = Vec3::Zero();      // m, run-time: tool position at activation, task frame
};

}  // namespace smp
