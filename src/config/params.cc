#include "smp/config/params.h"

#include <fmt/format.h>

namespace smp {
namespace {

std::string with_unit(const std::string& number, Quantity q) {
  const std::string_view unit = si_unit(q);
  return unit.empty() ? number : number + " " + std::string(unit);
}

std::string bound(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{:g}", x);
}

}  // namespace

std::string_view param_type_name(ParamType t) noexcept {
  switch (t) {
    case ParamType::kReal: return "number";
    case ParamType::kVector3: return "3-vector";
    case ParamType::kMatrix6: return "6x6 matrix";
    case ParamType::kBoolean: return "boolean";
    case ParamType::kInteger: return "integer";
    case ParamType::kChoice: return "choice";
    case ParamType::kWrench6: return "wrench";
    case ParamType::kArray5: return "5 numbers";
    case ParamType::kUint64: return "whole number";
    case ParamType::kText: return "text";
  }
  return "?";
}

std::string Range::text(Quantity q) const {
  // An infinite bound is never reached: shown open whatever the flag says.
  const bool lo_open = min_open || std::isinf(min), hi_open = max_open || std::isinf(max);
  const std::string s = fmt::format("{}{}, {}{}", lo_open ? "(" : "[", bound(min), bound(max),
                                    hi_open ? ")" : "]");
  return with_unit(s, q);
}

std::string format_value(double v, Quantity q) { return with_unit(fmt::format("{:g}", v), q); }

std::string format_value(const Vec3& v, Quantity q) {
  return with_unit(fmt::format("[{:g}, {:g}, {:g}]", v.x(), v.y(), v.z()), q);
}

}  // namespace smp
