#include "smp/primitives/rotation_limit.h"

#include <numbers>

#include "smp/primitives/rotation_measure.h"

namespace smp {

TypeDescription<RotationLimitParams> RotationLimit::description() {
  using P = Params;
  return {
      .type = "rotation_limit",
      .summary =
          "raises limit when the tool has turned an angle from its orientation at activation",
      .inputs = {{"pose", SignalKind::kSensor, "tool orientation, task frame"}},
      .output = OutputKind::kSensing,
      .events = {Event::kLimit},
      .params = {real("limit", &P::limit, Quantity::kAngle, Range::open_closed(0, std::numbers::pi),
                      "angle from the orientation at activation", true),
                 vector3("axes", &P::axes, Quantity::kDimensionless, Range::closed(0, 1.8),
                         "rotations measured (1) or left out (0), per axis"),
                 choice<&P::frame>("frame", "frame of the axes")},
  };
}

RotationLimit::RotationLimit(const Params& p) : ThresholdBase(p) {
  for (int i = 0; i < 3; ++i) {
    if (p_.axes[i] != 0.0 && p_.axes[i] != 1.0)
      reject("axes", "each component must be 0 (left out) or 1 (measured)");
  }
}

void RotationLimit::reset(const Signals& s) noexcept {
  rearm();
  start_ = s.task_T_tool.orientation;
}

void RotationLimit::step(const Signals& s) noexcept {
  const double value = held_rotation(start_, p_.axes, p_.frame, s).norm();  // rad
  report(value, value >= p_.limit, Event::kLimit);
}

}  // namespace smp
