#include "smp/primitives/threshold_base.h"

#include <fmt/format.h>

#include <string>

namespace smp {

Vec3 unit_or_zero(std::string_view type, const Vec3& direction) {
  const double n = direction.norm();
  if (n == 0.0) return Vec3::Zero();
  if (n < 1e-9) {
    throw ParamError(std::string(type), "direction",
                     fmt::format("= {} is too short to give a direction (norm {:g}); use [0, 0, 0] "
                                 "for the norm",
                                 format_value(direction, Quantity::kDimensionless), n));
  }
  return direction / n;
}

}  // namespace smp
