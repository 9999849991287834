#include "smp/primitives/hole_centering.h"

#include <fmt/format.h>

#include <cmath>

namespace smp {

TypeDescription<HoleCenteringParams> HoleCentering::description() {
  using P = Params;
  return {
      .type = "hole_centering",
      .summary = "moves a dither's centre toward free space and shrinks it as it centres",
      .inputs = {{"wrench", SignalKind::kSensor, "conditioned wrench, tool frame"},
                 {"dither", SignalKind::kAction, "the linear dither it adapts", "dither"}},
      .params = {real("gain", &P::gain, Quantity::kLinearAdmittance, Range::closed(0, 0.1),
                      "zero-point velocity per newton of mean force"),
                 real("shrink", &P::shrink, Quantity::kDimensionless, Range::closed(0, 0.9),
                      "fraction of amplitude lost after a period with contact"),
                 real("min_scale", &P::min_scale, Quantity::kDimensionless, Range::closed(0, 1),
                      "smallest amplitude scale"),
                 real("contact_force", &P::contact_force, Quantity::kForce,
                      Range::open_closed(0, 100), "peak force in a period that counts as contact")},
  };
}

HoleCentering::HoleCentering(const Params& p, const Dither& dither, const Signals& bus)
    : PrimitiveBase(p), dither_(&dither), period_samples_(0) {
  if (dither.params().linear_amplitude.norm() == 0.0) {
    reject("dither", "needs a dither with a linear amplitude");
  }
  const double n = bus.dt > 0.0 ? std::round(dither.period() / bus.dt) : 0.0;
  if (!(n >= 8)) {
    reject("dither", fmt::format("reads a dither whose period {:g} s is only {:g} samples at dt = "
                                 "{:g} s; it needs at least 8",
                                 dither.period(), n, bus.dt));
  }
  period_samples_ = static_cast<int>(n);
}

void HoleCentering::reset(const Signals&) noexcept {
  out_ = Output{};
  samples_ = 0;
  force_sum_ = force_peak_ = 0.0;
  displacement_ = displacement_sum_ = 0.0;
  scale_ = 1.0;
  centre_velocity_ = 0.0;
  mean_force_ = 0.0;
}

void HoleCentering::step(const Signals& s) noexcept {
  out_.events.clear();
  const Vec3 axis = dither_->axis_tool().head<3>().normalized();  // tool frame
  const double force = axis.dot(s.wrench.force());                // N, along the axis
  force_sum_ += force;
  force_peak_ = std::max(force_peak_, std::abs(force));
  displacement_sum_ += displacement_;
  if (++samples_ == period_samples_) {
    mean_force_ = force_sum_ / period_samples_;
    centre_velocity_ = p_.gain * mean_force_;
    if (force_peak_ > p_.contact_force) {
      // Scaling the dither about the current point would move its mean position by
      // (new - old) * (mean - current) of the unscaled displacement; drift that back over the
      // next period so that only the force moves the centre, whatever the dither's phase.
      const double new_scale = std::max(p_.min_scale, scale_ * (1.0 - p_.shrink));
      const double offset = displacement_sum_ / period_samples_ - displacement_;  // m
      centre_velocity_ -= (new_scale - scale_) * offset / (period_samples_ * s.dt);
      scale_ = new_scale;
    }
    samples_ = 0;
    force_sum_ = force_peak_ = displacement_sum_ = 0.0;
  }
  displacement_ += axis.dot(dither_->output().twist.linear()) * s.dt;
  out_.twist = (scale_ - 1.0) * dither_->output().twist;
  out_.twist.linear() += centre_velocity_ * axis;
  out_.sensing[kScale] = scale_;
  out_.sensing[kCentreVelocity] = centre_velocity_;
  out_.sensing[kMeanForce] = mean_force_;
}

}  // namespace smp
