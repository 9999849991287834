#include "smp/primitives/spiral_search.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace smp {

TypeDescription<SpiralSearchParams> SpiralSearch::description() {
  using P = Params;
  return {
      .type = "spiral_search",
      .summary = "Archimedean spiral at constant path speed in a plane, about the start point",
      .events = {Event::kLimit},
      .params = {real("pitch", &P::pitch, Quantity::kLength, Range::open_closed(0, 0.05),
                      "radial growth per turn", true),
                 real("speed", &P::speed, Quantity::kVelocity, Range::open_closed(0, 0.5),
                      "path speed"),
                 real("max_radius", &P::max_radius, Quantity::kLength, Range::open_closed(0, 0.5),
                      "radius at which the search ends", true),
                 vector3("axis_u", &P::axis_u, Quantity::kDimensionless, Range::positive(),
                         "in-plane direction the spiral starts along"),
                 vector3("axis_v", &P::axis_v, Quantity::kDimensionless, Range::positive(),
                         "in-plane direction the spiral turns towards, orthogonal to axis_u"),
                 choice<&P::frame>("frame", "frame the axes are given in")},
  };
}

SpiralSearch::SpiralSearch(const Params& p) : PrimitiveBase(p) {
  u_ = p_.axis_u.normalized();
  v_ = p_.axis_v.normalized();
  const double uv = u_.dot(v_);
  if (std::abs(uv) > 1e-6) {
    reject("axis_v", fmt::format("= {} is not orthogonal to axis_u = {} (|u.v| = {:g} once "
                                 "normalised, at most 1e-06)",
                                 format_value(p_.axis_v, Quantity::kDimensionless),
                                 format_value(p_.axis_u, Quantity::kDimensionless), std::abs(uv)));
  }
  v_ = (v_ - uv * u_).normalized();  // exactly orthogonal
  b_ = p_.pitch / (2.0 * std::numbers::pi);
  theta_max_ = p_.max_radius / b_;
}

void SpiralSearch::reset(const Signals&) noexcept {
  out_ = Output{};
  theta_ = 0.0;
  done_ = false;
}

Vec3 SpiralSearch::point(double theta) const noexcept {
  return b_ * theta * (std::cos(theta) * u_ + std::sin(theta) * v_);
}

double SpiralSearch::integrate(double theta, double dt) const noexcept {
  const auto rate = [this](double th) { return p_.speed / (b_ * std::sqrt(1.0 + th * th)); };
  const double k1 = rate(theta);
  const double k2 = rate(theta + 0.5 * dt * k1);
  const double k3 = rate(theta + 0.5 * dt * k2);
  const double k4 = rate(theta + dt * k3);
  return theta + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

void SpiralSearch::step(const Signals& s) noexcept {
  out_.events.clear();
  out_.twist = Twist::Zero();
  if (done_ || !(s.dt > 0.0)) return;
  double next = integrate(theta_, s.dt);
  if (next >= theta_max_) {
    next = theta_max_;
    done_ = true;
    out_.events.insert(Event::kLimit);
  }
  const Vec3 v = (point(next) - point(theta_)) / s.dt;
  out_.twist =
      Twist(v, Vec3::Zero()).rotated(rotation_between(Frame::kTool, p_.frame, s.task_T_tool));
  theta_ = next;
  out_.sensing[kRadius] = done_ ? p_.max_radius : b_ * theta_;  // exact at the limit, not b (r / b)
  out_.sensing[kTurns] = theta_ / (2.0 * std::numbers::pi);
}

}  // namespace smp
