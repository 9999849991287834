#include "smp/primitives/dither.h"

#include <cmath>
#include <numbers>

namespace smp {

TypeDescription<DitherParams> Dither::description() {
  using P = Params;
  constexpr double kTwoPi = 2 * std::numbers::pi;
  return {
      .type = "dither",
      .summary = "sinusoidal velocity along and/or about an axis",
      .params = {vector3("linear_amplitude", &P::linear_amplitude, Quantity::kVelocity,
                         Range::closed(0, 1), "peak linear velocity"),
                 vector3("angular_amplitude", &P::angular_amplitude, Quantity::kAngularVelocity,
                         Range::closed(0, 6.3), "peak angular velocity"),
                 real("frequency", &P::frequency, Quantity::kFrequency, Range::open_closed(0, 100),
                      "dither frequency", true),
                 real("phase", &P::phase, Quantity::kAngle, Range::closed(-kTwoPi, kTwoPi),
                      "phase at activation"),
                 choice<&P::frame>("frame", "frame the amplitudes are given in")},
  };
}

Dither::Dither(const Params& p) : PrimitiveBase(p) {
  amplitude_ << p_.linear_amplitude, p_.angular_amplitude;
  if (amplitude_.norm() == 0.0) {
    reject("linear_amplitude",
           "and angular_amplitude are both zero: a dither needs a non-zero amplitude");
  }
  axis_tool_ = amplitude_.normalized();
}

void Dither::reset(const Signals& s) noexcept {
  out_ = Output{};
  t0_ = s.t;
}

void Dither::step(const Signals& s) noexcept {
  out_.events.clear();
  const double wave = std::sin(2.0 * std::numbers::pi * p_.frequency * (s.t - t0_) + p_.phase);
  const Mat3 R = rotation_between(Frame::kTool, p_.frame, s.task_T_tool);
  const Twist unit_axis = Twist(amplitude_.normalized()).rotated(R);
  axis_tool_ = unit_axis.vector;
  out_.twist = (amplitude_.norm() * wave) * unit_axis;
  out_.sensing[kVelocity] = amplitude_.norm() * wave;
}

}  // namespace smp
