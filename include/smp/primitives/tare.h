#pragma once
// Tare: removes the force sensor's bias (N, N m, tool frame, about the tool point). After reset
// it averages the raw wrench over `window` s of continuous stillness (|v| < still_linear and
// |w| < still_angular, measured tool twist), restarting whenever the tool moves; then it holds
// that bias and outputs raw - bias. Until then it outputs raw. Sensing output "tared": 0, then 1.
#include <cstdint>

#include "smp/primitives/primitive_base.h"

namespace smp {

struct TareParams {
  double window = 0.2;          // s, still time averaged into the bias
  double still_linear = 1e-3;   // m/s, still while |v| is below this
  double still_angular = 1e-2;  // rad/s, and |w| is below this
};

class Tare final : public PrimitiveBase<Tare, TareParams> {
 public:
  static constexpr auto kSensing =
      std::to_array<SensingInfo>({{"tared", Quantity::kDimensionless}});
  static constexpr std::size_t kTared = slot(kSensing, "tared");
  static TypeDescription<Params> description();

  // raw: the sensor's wrench, tool frame; it must outlive the primitive.
  Tare(const Params& p, const Wrench& raw);  // @throw ParamError on an invalid parameter
  Tare(const Params& p, const Wrench&& raw) = delete;  // would dangle

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

  bool tared() const noexcept { return tared_; }
  const Wrench& bias() const noexcept { return bias_; }  // running mean, then the held bias
  std::int64_t samples() const noexcept { return samples_; }  // samples in that mean
  double still_time() const noexcept { return still_time_; }  // s, time those samples cover

 private:
  const Wrench* raw_;
  Wrench bias_;
  std::int64_t samples_ = 0;
  double still_time_ = 0.0;
  bool tared_ = false;
};

}  // namespace smp
