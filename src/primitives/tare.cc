#include "smp/primitives/tare.h"

namespace smp {

TypeDescription<TareParams> Tare::description() {
  using P = Params;
  return {
      .type = "tare",
      .summary = "removes the force sensor's bias, averaged while the tool is still",
      .inputs = {{"wrench", SignalKind::kSensor, "raw wrench, tool frame"},
                 {"twist", SignalKind::kSensor, "measured tool twist, tool frame"}},
      .output = OutputKind::kSensing,
      .params = {real("window", &P::window, Quantity::kTime, Range::open_closed(0, 60),
                      "still time averaged into the bias"),
                 real("still_linear", &P::still_linear, Quantity::kVelocity,
                      Range::open_closed(0, 1),
                      "the tool is still while its linear speed is below this"),
                 real("still_angular", &P::still_angular, Quantity::kAngularVelocity,
                      Range::open_closed(0, 6.3),
                      "the tool is still while its angular speed is below this")},
  };
}

Tare::Tare(const Params& p, const Wrench& raw) : PrimitiveBase(p), raw_(&raw) {}

void Tare::reset(const Signals&) noexcept {
  out_ = Output{};
  bias_ = Wrench::Zero();
  samples_ = 0;
  still_time_ = 0.0;
  tared_ = false;
}

void Tare::step(const Signals& s) noexcept {
  out_.events.clear();
  const Wrench& raw = *raw_;
  if (!tared_) {
    // A NaN twist compares false, so it counts as motion; a non-finite sample also restarts.
    const bool still = s.twist.linear().norm() < p_.still_linear &&
                       s.twist.angular().norm() < p_.still_angular && raw.allFinite();
    if (still) {
      ++samples_;  // running mean: no growing sum, exact for a constant input
      bias_.vector += (raw.vector - bias_.vector) / static_cast<double>(samples_);
      still_time_ += s.dt;
      tared_ = still_time_ >= p_.window * (1.0 - 1e-9);  // 0.1 s at 1 kHz is 100 samples
    } else {
      bias_ = Wrench::Zero();
      samples_ = 0;
      still_time_ = 0.0;
    }
  }
  out_.wrench = tared_ ? raw - bias_ : raw;
  out_.sensing[kTared] = tared_ ? 1.0 : 0.0;
}

}  // namespace smp
