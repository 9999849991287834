#include "smp/primitives/orientation_hold.h"

#include <Eigen/Geometry>

namespace smp {

const std::array<ParamSpec<OrientationHold::Params>, 4>& OrientationHold::param_specs() {
  using P = Params;
  static const std::array<ParamSpec<P>, 4> specs{
      vector3("axes", &P::axes, Quantity::kDimensionless, Range::closed(0, 1.8),
              "rotations held (1) or free (0), per axis"),
      real("time_constant", &P::time_constant, Quantity::kTime, Range::open_closed(0, 100),
           "time to return to within free_angle (1/e)"),
      real("free_angle", &P::free_angle, Quantity::kAngle, Range::closed(0, 1.6),
           "slack about the held orientation"),
      choice<&P::frame>("frame", "frame of the axes"),
  };
  return specs;
}

const PrimitiveInfo& OrientationHold::describe() {
  static const PrimitiveInfo info{
      .type = "orientation_hold",
      .summary = "rotational spring toward the orientation at activation (beside an accommodation)",
      .inputs = {{"pose", SignalKind::kSensor, "tool orientation, task frame"}},
      .output = OutputKind::kAction,
      .sink = ActionSink::kReference,
      .sensing_outputs = {{"angle", Quantity::kAngle}},
      .events = {},
      .params = param_infos(param_specs()),
  };
  return info;
}

OrientationHold::OrientationHold(const Params& p) : p_(p) {
  validate("orientation_hold", param_specs(), p_);
  for (int i = 0; i < 3; ++i) {
    if (p_.axes[i] != 0.0 && p_.axes[i] != 1.0)
      throw ParamError("orientation_hold", "axes", "each component must be 0 (free) or 1 (held)");
  }
}

void OrientationHold::reset(const Signals& s) noexcept {
  out_ = Output{};
  held_ = s.task_T_tool.orientation;
}

void OrientationHold::step(const Signals& s) noexcept {
  out_.events.clear();
  const Quat& now = s.task_T_tool.orientation;
  const Eigen::AngleAxisd error(now * held_.conjugate());  // task frame; angle in [0, pi]
  const Vec3 theta = error.angle() * error.axis();         // rad, task frame
  const Mat3 frame_R_task = rotation_between(p_.frame, Frame::kTask, s.task_T_tool);
  const Vec3 held = frame_R_task.transpose() * p_.axes.cwiseProduct(frame_R_task * theta);
  const double angle = held.norm();                         // rad
  const double excess = angle - p_.free_angle;              // rad, beyond the slack
  const Vec3 omega_task =
      excess > 0.0 ? Vec3(-held * (excess / (angle * p_.time_constant))) : Vec3::Zero();  // rad/s
  out_.twist = Twist(Vec3::Zero(), s.task_T_tool.rotation().transpose() * omega_task);
  out_.sensing[0] = angle;
}

}  // namespace smp
