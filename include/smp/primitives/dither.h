#pragma once
// Dither: a sinusoidal velocity along and/or about an axis,
//   v(t) = A sin(2 pi f (t - t0) + phase),  t0 = activation time, A = [linear; angular] amplitude.
// Several dithers at different frequencies sum into a complex trajectory (paper, section 3.2).
// Position excursion per axis is |A|/(2 pi f) about the mean; phase = pi/2 centres it on the
// start point, phase = 0 (the default, as in the paper) moves to one side first.
// Sensing output "velocity": the signed scalar |A| sin(...) along the unit axis A/|A|; the
// correlation primitive reads it together with axis_tool().
#include "smp/primitives/primitive_base.h"

namespace smp {

struct DitherParams {
  Vec3 linear_amplitude = Vec3::Zero();   // m/s, peak linear velocity
  Vec3 angular_amplitude = Vec3::Zero();  // rad/s, peak angular velocity
  double frequency = 1.0;                 // Hz
  double phase = 0.0;                     // rad
  Frame frame = Frame::kTool;             // frame of both amplitudes
};

class Dither final : public PrimitiveBase<Dither, DitherParams> {
 public:
  static constexpr auto kSensing = std::to_array<SensingInfo>({{"velocity", Quantity::kVelocity}});
  static constexpr std::size_t kVelocity = slot(kSensing, "velocity");
  static TypeDescription<Params> description();

  explicit Dither(const Params& p);  // @throw ParamError, also if both amplitudes are zero

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

  double period() const noexcept { return 1.0 / p_.frequency; }    // s
  double amplitude() const noexcept { return amplitude_.norm(); }  // |A|, mixed m/s and rad/s
  // Unit axis of the dither in the tool frame, as of the last step (changes with orientation
  // when the dither is given in the task frame).
  const Vec6& axis_tool() const noexcept { return axis_tool_; }

 private:
  Vec6 amplitude_;   // [linear; angular] in p_.frame
  Vec6 axis_tool_;   // unit, tool frame
  double t0_ = 0.0;  // s, activation time
};

}  // namespace smp
