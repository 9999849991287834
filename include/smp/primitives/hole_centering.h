#pragma once
// Hole centering (nonlinear perturbation, paper section 2.2): adapts the zero point and the
// amplitude of a linear dither from the sensed force. Over each dither period it averages the
// force along the dither's axis: a part that strikes one side of a hole more than the other
// feels a net push away from that side, so the dither's centre is moved along that push
// (zero-point velocity = gain * mean force, held through the next period); after a period in
// which the force peaked above contact_force the amplitude is scaled down by (1 - shrink),
// to no less than min_scale (with a drift that keeps the scaling from moving the centre). The output is a correction that, summed with the dither's own
// output, gives  scale * dither + centre velocity:  (scale - 1) * dither + v_c * axis.
// The dither must step before this primitive in a cycle. Tool frame throughout.
// Sensing outputs: "scale" (1), "centre_velocity" (m/s), "mean_force" (N, last period).
#include "smp/primitives/dither.h"

namespace smp {

struct HoleCenteringParams {
  double gain = 1e-3;          // (m/s)/N, zero-point velocity per newton of mean force
  double shrink = 0.1;         // 1, fraction the amplitude loses after a period with contact
  double min_scale = 0.1;      // 1, smallest amplitude scale
  double contact_force = 0.5;  // N, peak |force| in a period that counts as contact
};

class HoleCentering final : public PrimitiveBase<HoleCentering, HoleCenteringParams> {
 public:
  static constexpr auto kSensing =
      std::to_array<SensingInfo>({{"scale", Quantity::kDimensionless},
                                  {"centre_velocity", Quantity::kVelocity},
                                  {"mean_force", Quantity::kForce}});
  static constexpr std::size_t kScale = slot(kSensing, "scale");
  static constexpr std::size_t kCentreVelocity = slot(kSensing, "centre_velocity");
  static constexpr std::size_t kMeanForce = slot(kSensing, "mean_force");
  static TypeDescription<Params> description();

  // Binds to a dither with a linear amplitude (outliving this); the period in samples comes
  // from bus.dt. @throw ParamError on a bad parameter, an angular-only dither or < 8 samples.
  HoleCentering(const Params& p, const Dither& dither, const Signals& bus);

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

  double scale() const noexcept { return scale_; }
  double centre_velocity() const noexcept { return centre_velocity_; }  // m/s along the axis

 private:
  const Dither* dither_;
  int period_samples_;
  int samples_ = 0;             // in the current period
  double force_sum_ = 0.0;      // N, sum over the current period
  double force_peak_ = 0.0;     // N, max |force| in the current period
  double displacement_ = 0.0;   // m, the unscaled dither's own travel along the axis
  double displacement_sum_ = 0.0;  // m, its sum over the current period
  double scale_ = 1.0;
  double centre_velocity_ = 0.0;
  double mean_force_ = 0.0;     // N, last complete period
};

}  // namespace smp
