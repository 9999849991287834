#include "smp/primitives/low_pass.h"

#include <cmath>
#include <numbers>

namespace smp {

TypeDescription<LowPassParams> LowPass::description() {
  using P = Params;
  return {
      .type = "low_pass",
      .summary = "first-order low-pass of the wrench",
      .inputs = {{"wrench", SignalKind::kSensor, "wrench to filter, tool frame"}},
      .output = OutputKind::kSensing,
      .params = {real("cutoff", &P::cutoff, Quantity::kFrequency, Range::open_closed(0, 10000),
                      "-3 dB cutoff frequency", true)},
  };
}

LowPass::LowPass(const Params& p, const Wrench& in) : PrimitiveBase(p), in_(&in) {}

void LowPass::reset(const Signals&) noexcept {
  out_ = Output{};
  started_ = false;
}

void LowPass::step(const Signals& s) noexcept {
  out_.events.clear();
  if (s.dt != dt_) {  // -expm1(-x) = 1 - exp(-x) without cancellation for small f_c dt
    dt_ = s.dt;
    a_ = dt_ > 0.0 ? -std::expm1(-2.0 * std::numbers::pi * p_.cutoff * dt_) : 0.0;  // else hold
  }
  if (!started_) {
    out_.wrench = *in_;
    started_ = true;
  } else {
    out_.wrench.vector += a_ * (in_->vector - out_.wrench.vector);
  }
}

}  // namespace smp
