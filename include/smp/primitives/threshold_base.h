#pragma once
// What the threshold terminations (ForceLimit, TorqueLimit, DistanceLimit, RotationLimit,
// Timeout) share. Each reads one signal, reports it as its one sensing output and raises its
// event in the first step the value reaches its limit (value >= limit), once per activation:
// reset() re-arms. A value already past the limit at activation raises the event in the first
// step. A `direction` of zero measures the vector's norm; otherwise the signed component along
// direction / |direction|, so a limit is reached only on that side. Table 1: sensor -> sensing,
// i.e. sensor fusion.
#include <string_view>

#include "smp/primitives/primitive_base.h"

namespace smp {

// The one-shot latch and the sensing output of a threshold type.
template <class Derived, class P>
class ThresholdBase : public PrimitiveBase<Derived, P> {
 protected:
  using PrimitiveBase<Derived, P>::PrimitiveBase;

  void rearm() noexcept {
    this->out_ = Output{};
    fired_ = false;
  }
  // One step's result: value into the sensing output, `e` raised if reached for the first time.
  void report(double value, bool reached, Event e) noexcept {
    static_assert(Derived::kSensing.size() == 1, "a threshold type reports one value");
    this->out_.events.clear();
    this->out_.sensing[kValue] = value;
    if (reached && !fired_) {
      fired_ = true;
      this->out_.events.insert(e);
    }
  }

 private:
  static constexpr std::size_t kValue = 0;  // the type's one sensing output
  bool fired_ = false;
};

// direction / |direction|, or zero for a zero direction (measure the norm instead).
// @throw ParamError when the direction is too short to normalise.
Vec3 unit_or_zero(std::string_view type, const Vec3& direction);

// |x| for a zero unit, else the signed component of x along unit (same frame).
inline double measure(const Vec3& x, const Vec3& unit) noexcept {
  return unit.squaredNorm() == 0.0 ? x.norm() : unit.dot(x);
}

// The `direction` parameter of the types that measure a vector (1, in the type's `frame`).
template <class P>
ParamSpec<P> direction_param() {
  return vector3<P>("direction", &P::direction, Quantity::kDimensionless, Range::non_negative(),
                    "zero: the norm; else measure along this direction");
}

}  // namespace smp
