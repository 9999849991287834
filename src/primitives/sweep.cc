#include "smp/primitives/sweep.h"

#include <cmath>
#include <numbers>

namespace smp {

TypeDescription<SweepParams> Sweep::description() {
  using P = Params;
  constexpr double kTwoPi = 2 * std::numbers::pi;
  return contact_description<P>(
      "sweep", "sinusoidal linear + angular sweep that seeks an edge, then keeps contact",
      {vector3("direction", &P::direction, Quantity::kDimensionless, Range::positive(),
               "approach and maintenance direction (any length but zero)", true),
       real("approach_speed", &P::approach_speed, Quantity::kVelocity, Range::closed(0, 0.5),
            "speed along the direction while sweeping"),
       vector3("linear_amplitude", &P::linear_amplitude, Quantity::kVelocity, Range::closed(0, 1),
               "peak linear velocity of the sinusoid"),
       vector3("angular_amplitude", &P::angular_amplitude, Quantity::kAngularVelocity,
               Range::closed(0, 6.3), "peak angular velocity of the sinusoid"),
       real("frequency", &P::frequency, Quantity::kFrequency, Range::open_closed(0, 100),
            "sinusoid frequency"),
       real("phase", &P::phase, Quantity::kAngle, Range::closed(-kTwoPi, kTwoPi),
            "sinusoid phase at activation"),
       choice<&P::frame>("frame", "frame of the direction and amplitudes")});
}

Sweep::Sweep(const Params& p) : PrimitiveBase(p), monitor_(p) {
  check_contact_params(type_name(), p_);
  p_.direction.normalize();
  amplitude_ << p_.linear_amplitude, p_.angular_amplitude;
  if (amplitude_.norm() == 0.0) {
    reject("linear_amplitude",
           "and angular_amplitude are both zero: use a guarded_move for a straight approach");
  }
}

void Sweep::reset(const Signals& s) noexcept {
  out_ = Output{};
  t0_ = s.t;
  monitor_.reset(s.task_T_tool.position);
}

void Sweep::step(const Signals& s) noexcept {
  out_.events.clear();
  const Mat3 tool_R_frame = rotation_between(Frame::kTool, p_.frame, s.task_T_tool);
  const Vec3 d_tool = tool_R_frame * p_.direction;
  const Vec3 d_task = s.task_T_tool.rotation() * d_tool;
  const double opposing = -s.wrench.force().dot(d_tool);
  monitor_.update(s.t, opposing, s.task_T_tool, d_task,
                  s.task_T_tool.rotation() * s.v_ref_prev.linear(), s.dt, out_.events);

  switch (monitor_.phase()) {
    case ContactPhase::kSeeking: {
      const double wave = std::sin(2.0 * std::numbers::pi * p_.frequency * (s.t - t0_) + p_.phase);
      out_.twist = Twist(Vec6(wave * amplitude_)).rotated(tool_R_frame);
      out_.twist.linear() += p_.approach_speed * d_tool;
      break;
    }
    case ContactPhase::kMaintaining:
      out_.twist = Twist(Vec3(p_.stick_speed * d_tool), Vec3::Zero());
      break;
    case ContactPhase::kLost:
    case ContactPhase::kFault:
      out_.twist = Twist::Zero();
      break;
  }
  monitor_.sense(opposing, out_.sensing);
}

}  // namespace smp
