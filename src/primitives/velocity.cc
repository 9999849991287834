#include "smp/primitives/velocity.h"

namespace smp {

TypeDescription<VelocityParams> Velocity::description() {
  using P = Params;
  return {
      .type = "velocity",
      .summary = "constant twist",
      .params = {vector3("linear", &P::linear, Quantity::kVelocity, Range::closed(0, 2),
                         "linear velocity"),
                 vector3("angular", &P::angular, Quantity::kAngularVelocity, Range::closed(0, 6.3),
                         "angular velocity"),
                 choice<&P::frame>("frame", "frame the velocity is given in")},
  };
}

void Velocity::reset(const Signals&) noexcept { out_ = Output{}; }

void Velocity::step(const Signals& s) noexcept {
  out_.events.clear();
  const Twist v(p_.linear, p_.angular);
  out_.twist = v.rotated(rotation_between(Frame::kTool, p_.frame, s.task_T_tool));
}

}  // namespace smp
