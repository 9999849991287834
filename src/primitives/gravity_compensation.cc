#include "smp/primitives/gravity_compensation.h"

namespace smp {

TypeDescription<GravityCompensationParams> GravityCompensation::description() {
  using P = Params;
  return {
      .type = "gravity_compensation",
      .summary = "removes the tool's weight from the wrench",
      .inputs = {{"wrench", SignalKind::kSensor, "wrench on the tool, tool frame"},
                 {"pose", SignalKind::kSensor, "tool pose in the task frame"}},
      .output = OutputKind::kSensing,
      .params = {real("mass", &P::mass, Quantity::kMass, Range::closed(0, 50),
                      "mass of the tool (gripper + part) beyond the sensor", true),
                 vector3("center_of_mass", &P::center_of_mass, Quantity::kLength,
                         Range::closed(0, 1), "centre of mass, tool frame, from the tool point"),
                 // No acceleration quantity exists: the range bounds |g| in m/s^2.
                 vector3("gravity", &P::gravity, Quantity::kAcceleration, Range::closed(0, 20),
                         "gravitational acceleration in the task frame, m/s^2")},
  };
}

GravityCompensation::GravityCompensation(const Params& p, const Wrench& raw)
    : PrimitiveBase(p), raw_(&raw), weight_task_(p.mass * p.gravity) {}

void GravityCompensation::reset(const Signals&) noexcept {
  out_ = Output{};
  weight_ = Wrench::Zero();
}

void GravityCompensation::step(const Signals& s) noexcept {
  out_.events.clear();
  const Vec3 f = s.task_T_tool.rotation().transpose() * weight_task_;  // tool_R_task m g_task
  weight_ = Wrench(f, Vec3(p_.center_of_mass.cross(f)));
  out_.wrench = *raw_ - weight_;
}

}  // namespace smp
