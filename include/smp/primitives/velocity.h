#pragma once
// Velocity: a constant twist, the simplest action (a trajectory source, no inputs).
#include "smp/primitives/primitive_base.h"

namespace smp {

struct VelocityParams {
  Vec3 linear = Vec3::Zero();   // m/s
  Vec3 angular = Vec3::Zero();  // rad/s
  Frame frame = Frame::kTool;   // frame the two vectors are given in
};

class Velocity final : public PrimitiveBase<Velocity, VelocityParams> {
 public:
  static TypeDescription<Params> description();

  explicit Velocity(const Params& p) : PrimitiveBase(p) {}  // @throw ParamError

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;
};

}  // namespace smp
