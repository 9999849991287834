#pragma once
// LowPass: first-order low-pass of the wrench, per component (N, N m, tool frame), discretised
// exactly for an input held over each period: y_k = y_{k-1} + a (x_k - y_{k-1}),
// a = 1 - exp(-2 pi f_c dt), dt = Signals::dt. The first step after reset outputs the input.
#include "smp/primitives/primitive_base.h"

namespace smp {

struct LowPassParams {
  double cutoff = 10.0;  // Hz, -3 dB frequency f_c
};

class LowPass final : public PrimitiveBase<LowPass, LowPassParams> {
 public:
  static TypeDescription<Params> description();

  // in: the wrench to filter, tool frame; it must outlive the primitive.
  LowPass(const Params& p, const Wrench& in);  // @throw ParamError on an invalid parameter
  LowPass(const Params& p, const Wrench&& in) = delete;  // would dangle

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

  double gain() const noexcept { return a_; }  // a for the last period seen (0 before any)

 private:
  const Wrench* in_;
  double dt_ = 0.0;  // s, period `a_` was computed for
  double a_ = 0.0;
  bool started_ = false;
};

}  // namespace smp
