#pragma once
// Correlation (active sensing, paper section 4): the normalised correlation (eq. 2) of a dither's
// commanded velocity with another signal along the dither's axis, over a sliding window of one
// dither period (the nearest whole number of control periods). By default the other signal is
// the reference velocity v_ref: while the part moves freely v_ref follows the command and C sits
// near pi^2/8; when a constraint stops the motion along the axis C falls. Crossing the
// threshold (default: below 0.95) raises `goal`.
// Timing: v_ref and v_cmd are read from the bus as the previous cycle's values, so the
// correlation pairs them with the dither's previous-cycle command: the two stay aligned, the
// value lags one sample. The dither must step before this primitive in a cycle.
// Sensing output "value": C, NaN until the first full period.
#include "smp/primitives/dither.h"
#include "smp/primitives/sliding_correlation.h"

namespace smp {

enum class CorrelationCrossing { kBelow, kAbove };  // goal when C goes below / above the threshold
enum class CorrelationAgainst {
  kReferenceVelocity,  // v_ref (previous cycle), the paper's choice
  kCommandedVelocity,  // v_cmd (previous cycle)
  kMeasuredVelocity,   // measured tool twist (this cycle)
  kWrench,             // conditioned wrench (this cycle), the paper's section 2.3 variant
};
template <>
struct ChoiceNames<CorrelationCrossing> {
  static constexpr std::array<std::string_view, 2> names{"below", "above"};
};
template <>
struct ChoiceNames<CorrelationAgainst> {
  static constexpr std::array<std::string_view, 4> names{"reference_velocity", "commanded_velocity",
                                                         "measured_velocity", "wrench"};
};

struct CorrelationParams {
  double threshold = 0.95;  // 1, value of C that recognises the goal
  CorrelationCrossing crossing = CorrelationCrossing::kBelow;
  CorrelationAgainst against = CorrelationAgainst::kReferenceVelocity;
  double hold = 0.0;  // s, C must stay past the threshold this long
};

class Correlation final : public PrimitiveBase<Correlation, CorrelationParams> {
 public:
  using Crossing = CorrelationCrossing;
  using Against = CorrelationAgainst;
  static constexpr auto kSensing =
      std::to_array<SensingInfo>({{"value", Quantity::kDimensionless}});
  static constexpr std::size_t kValue = slot(kSensing, "value");
  static TypeDescription<Params> description();

  // Binds to the dither it reads and to the cycle's bus (outliving this), sizes the window from
  // the dither's period and bus.dt. @throw ParamError on a bad parameter or a window < 8 samples.
  Correlation(const Params& p, const Dither& command, const Signals& bus);

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

  std::size_t window() const noexcept { return window_.window(); }  // samples
  double value() const noexcept { return window_.value(); }

 private:
  const Dither* command_;
  const Vec6* other_;       // the bus field correlated with the command
  bool other_is_previous_;  // true for v_ref and v_cmd: pair with the previous command
  SlidingCorrelation window_;
  double previous_command_ = 0.0;
  bool have_previous_ = false;
  bool past_ = false;        // C is past the threshold (crossing direction)
  double past_since_ = 0.0;  // s
  bool raised_ = false;      // goal raised in this activation
};

}  // namespace smp
