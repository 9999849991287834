#include "smp/primitives/guarded_move.h"

namespace smp {

TypeDescription<GuardedMoveParams> GuardedMove::description() {
  using P = Params;
  return contact_description<P>(
      "guarded_move", "move until contact, keep contact, detect its loss",
      {vector3("direction", &P::direction, Quantity::kDimensionless, Range::positive(),
               "direction of motion (any length but zero)", true),
       real("speed", &P::speed, Quantity::kVelocity, Range::open_closed(0, 0.5), "approach speed"),
       choice<&P::frame>("frame", "frame the direction is given in")});
}

GuardedMove::GuardedMove(const Params& p) : PrimitiveBase(p), monitor_(p) {
  check_contact_params(type_name(), p_);
  p_.direction.normalize();
}

void GuardedMove::reset(const Signals& s) noexcept {
  out_ = Output{};
  monitor_.reset(s.task_T_tool.position);
}

void GuardedMove::step(const Signals& s) noexcept {
  out_.events.clear();
  const Vec3 d_tool = rotation_between(Frame::kTool, p_.frame, s.task_T_tool) * p_.direction;
  const Vec3 d_task = s.task_T_tool.rotation() * d_tool;
  const double opposing = -s.wrench.force().dot(d_tool);
  monitor_.update(s.t, opposing, s.task_T_tool, d_task,
                  s.task_T_tool.rotation() * s.v_ref_prev.linear(), s.dt, out_.events);

  double speed = 0.0;
  if (monitor_.phase() == ContactPhase::kSeeking) speed = p_.speed;
  if (monitor_.phase() == ContactPhase::kMaintaining) speed = p_.stick_speed;
  out_.twist = Twist(Vec3(speed * d_tool), Vec3::Zero());
  monitor_.sense(opposing, out_.sensing);
}

}  // namespace smp
