#pragma once
// Orientation hold: a rotational spring toward the orientation the tool had when the primitive
// became active, slack within free_angle of it. Summed into v_ref beside an accommodation (it
// is a reference term), it bounds what the accommodation's pure damping does about the held
// axes: within free_angle the tool complies freely (a tilt error can be taken out), beyond it a
// steady torque tau tilts the tool by A tau time_constant more and no further (A: the
// accommodation's angular admittance, rad/s/Nm), where the accommodation alone would turn the
// tool without end.
//   theta = S (rotation vector of task_R_tool * held^T)  (task frame; S: `axes`, 1 held, 0
//           free, in `frame`; rotation_measure.h)
//   omega = -theta (|theta| - free_angle) / (|theta| time_constant)  when |theta| > free_angle,
//           else 0
// Output in the tool frame. Sensing output: "angle" (rad), |theta|.
#include "smp/primitives/primitive_base.h"

namespace smp {

struct OrientationHoldParams {
  Vec3 axes = Vec3(1, 1, 0);   // 1, which rotations are held (1) or left free (0)
  double time_constant = 0.5;  // s, how fast the tool returns to within free_angle
  double free_angle = 0.0;     // rad, the slack about the held orientation
  Frame frame = Frame::kTask;  // frame of `axes`
};

class OrientationHold final : public PrimitiveBase<OrientationHold, OrientationHoldParams> {
 public:
  static constexpr auto kSensing = std::to_array<SensingInfo>({{"angle", Quantity::kAngle}});
  static constexpr std::size_t kAngle = slot(kSensing, "angle");
  static TypeDescription<Params> description();

  explicit OrientationHold(const Params& p);  // @throw ParamError on an invalid parameter

  void reset(const Signals& s) noexcept override;  // holds the orientation it has now
  void step(const Signals& s) noexcept override;

 private:
  Quat held_ = Quat::Identity();  // task_R_tool at activation
};

}  // namespace smp
