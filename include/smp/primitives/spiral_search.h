#pragma once
// SpiralSearch: an Archimedean spiral about the start point in the plane (u, v) of `frame`, at
// constant path speed: p(theta) = b theta (cos theta u + sin theta v), b = pitch / (2 pi) (m/rad),
// dtheta/dt = speed / (b sqrt(1 + theta^2)). Lengths m, speed m/s; output twist in the tool frame.
//
// Inputs = {}: the path depends on no measurement (it is open loop, like Velocity and Dither), so
// this is a trajectory source (Table 1: complex trajectory). task_T_tool is read only to express a
// task-frame spiral in the tool frame, the same frame plumbing Velocity and Dither do; it is not
// fed back (a tool held back by friction is not made to catch up).
// Each step integrates theta over dt (RK4) and outputs the chord velocity
// v = (p(theta_next) - p(theta)) / dt, so a servo that moves exactly as commanded stays on the
// spiral. Path speed is `speed` to O((speed dt / pitch)^2) near the centre. The step that reaches
// max_radius is cut to end on it exactly, raises Event::kLimit, and every later step outputs zero.
// Sensing outputs: "radius" (m, b theta) and "turns" (theta / 2 pi).
#include "smp/primitives/primitive_base.h"

namespace smp {

struct SpiralSearchParams {
  double pitch = 0.002;         // m, radial growth per turn (at most the capture range)
  double speed = 0.005;         // m/s, path speed
  double max_radius = 0.01;     // m, search ends (kLimit) when the radius reaches it
  Vec3 axis_u = Vec3::UnitX();  // 1, spiral starts along u (normalised at construction)
  Vec3 axis_v = Vec3::UnitY();  // 1, then turns towards v (orthogonal to u)
  Frame frame = Frame::kTool;   // frame of axis_u and axis_v
};

class SpiralSearch final : public PrimitiveBase<SpiralSearch, SpiralSearchParams> {
 public:
  static constexpr auto kSensing = std::to_array<SensingInfo>(
      {{"radius", Quantity::kLength}, {"turns", Quantity::kDimensionless}});
  static constexpr std::size_t kRadius = slot(kSensing, "radius");
  static constexpr std::size_t kTurns = slot(kSensing, "turns");
  static TypeDescription<Params> description();

  // @throw ParamError on an invalid parameter, a zero-length axis, or |u.v| > 1e-6 once normalised
  explicit SpiralSearch(const Params& p);

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

  double theta() const noexcept { return theta_; }  // rad, spiral angle after the last step
  bool finished() const noexcept { return done_; }  // max_radius reached

 private:
  Vec3 point(double theta) const noexcept;                   // m, p(theta) in p_.frame
  double integrate(double theta, double dt) const noexcept;  // rad, RK4 step of dtheta/dt

  Vec3 u_, v_;              // orthonormal, in p_.frame
  double b_ = 0.0;          // m/rad, pitch / (2 pi)
  double theta_max_ = 0.0;  // rad, max_radius / b
  double theta_ = 0.0;      // rad, run-time
  bool done_ = false;       // run-time
};

}  // namespace smp
