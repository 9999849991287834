#pragma once
// GravityCompensation: removes the tool's weight from the wrench (N, N m, tool frame, about the
// tool point): out = raw - [f_g; c x f_g], f_g = m tool_R_task g_task, c the centre of mass in
// the tool frame, g_task the gravitational acceleration (m/s^2) in the task frame.
#include "smp/primitives/primitive_base.h"

namespace smp {

struct GravityCompensationParams {
  double mass = 0.0;                     // kg, tool (gripper + part) beyond the sensor
  Vec3 center_of_mass = Vec3::Zero();    // m, tool frame, from the tool point
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  // m/s^2, task frame
};

class GravityCompensation final
    : public PrimitiveBase<GravityCompensation, GravityCompensationParams> {
 public:
  static TypeDescription<Params> description();

  // raw: the wrench the world applies to the tool, tool frame; it must outlive the primitive.
  GravityCompensation(const Params& p, const Wrench& raw);  // @throw ParamError
  GravityCompensation(const Params& p, const Wrench&& raw) = delete;  // would dangle

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

  const Wrench& weight() const noexcept { return weight_; }  // removed in the last step, tool frame

 private:
  const Wrench* raw_;
  Vec3 weight_task_;  // N, m g_task
  Wrench weight_;     // N, N m, tool frame, about the tool point
};

}  // namespace smp
