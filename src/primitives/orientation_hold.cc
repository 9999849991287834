#include "smp/primitives/orientation_hold.h"

#include "smp/primitives/rotation_measure.h"

namespace smp {

TypeDescription<OrientationHoldParams> OrientationHold::description() {
  using P = Params;
  return {
      .type = "orientation_hold",
      .summary = "rotational spring toward the orientation at activation (beside an accommodation)",
      .inputs = {{"pose", SignalKind::kSensor, "tool orientation, task frame"}},
      .sink = ActionSink::kReference,
      .params = {vector3("axes", &P::axes, Quantity::kDimensionless, Range::closed(0, 1.8),
                         "rotations held (1) or free (0), per axis"),
                 real("time_constant", &P::time_constant, Quantity::kTime,
                      Range::open_closed(0, 100), "time to return to within free_angle (1/e)"),
                 real("free_angle", &P::free_angle, Quantity::kAngle, Range::closed(0, 1.6),
                      "slack about the held orientation"),
                 choice<&P::frame>("frame", "frame of the axes")},
  };
}

OrientationHold::OrientationHold(const Params& p) : PrimitiveBase(p) {
  for (int i = 0; i < 3; ++i) {
    if (p_.axes[i] != 0.0 && p_.axes[i] != 1.0)
      reject("axes", "each component must be 0 (free) or 1 (held)");
  }
}

void OrientationHold::reset(const Signals& s) noexcept {
  out_ = Output{};
  held_ = s.task_T_tool.orientation;
}

void OrientationHold::step(const Signals& s) noexcept {
  out_.events.clear();
  const Vec3 held = held_rotation(held_, p_.axes, p_.frame, s);  // rad, task frame
  const double angle = held.norm();                              // rad
  const double excess = angle - p_.free_angle;              // rad, beyond the slack
  const Vec3 omega_task =
      excess > 0.0 ? Vec3(-held * (excess / (angle * p_.time_constant))) : Vec3::Zero();  // rad/s
  out_.twist = Twist(Vec3::Zero(), s.task_T_tool.rotation().transpose() * omega_task);
  out_.sensing[kAngle] = angle;
}

}  // namespace smp
