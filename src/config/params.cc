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

void check_real(std::string_view type, const ParamInfo& info, double value) {
  const std::string t(type), n(info.name);
  if (!std::isfinite(value) && !(std::isinf(value) && info.range.contains(value))) {
    throw ParamError(t, n, fmt::format("= {} is not a finite number", value));
  }
  if (!info.range.contains(value)) {
    throw ParamError(t, n, fmt::format("= {} is out of range {}", format_value(value, info.quantity),
                                       info.range.text(info.quantity)));
  }
}

void check_vector3(std::string_view type, const ParamInfo& info, const Vec3& value) {
  const std::string t(type), n(info.name);
  if (!value.allFinite()) {
    throw ParamError(t, n, fmt::format("= {} is not finite", format_value(value, info.quantity)));
  }
  if (!info.range.contains(value.norm())) {
    throw ParamError(t, n,
                     fmt::format("= {} has norm {:g}, out of range {}",
                                 format_value(value, info.quantity), value.norm(),
                                 info.range.text(info.quantity)));
  }
}

void check_integer(std::string_view type, const ParamInfo& info, int value) {
  if (info.type == ParamType::kChoice) {
    if (value < 0 || static_cast<std::size_t>(value) >= info.choices.size()) {
      throw ParamError(std::string(type), std::string(info.name),
                       fmt::format("= {} is not one of its {} choices", value, info.choices.size()));
    }
    return;
  }
  if (!info.range.contains(value)) {
    throw ParamError(std::string(type), std::string(info.name),
                     fmt::format("= {} is out of range {}", value, info.range.text(info.quantity)));
  }
}

}  // namespace smp

namespace smp {

void check_matrix6(std::string_view type, const ParamInfo& info, const Mat6& value) {
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      if (!std::isfinite(value(r, c))) {
        throw ParamError(std::string(type), std::string(info.name),
                         fmt::format("has a non-finite entry {} at row {}, column {}", value(r, c),
                                     r + 1, c + 1));
      }
    }
  }
}

}  // namespace smp
