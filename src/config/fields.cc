#include "smp/config/fields.h"

#include <fmt/format.h>

namespace smp::config {
namespace {

std::string with_unit(std::string number, Quantity q) {
  const std::string_view unit = si_unit(q);
  return unit.empty() ? number : number + " " + std::string(unit);
}

std::optional<ValueProblem> real_problem(std::string where, double v, Quantity q, const Range& r) {
  if (!std::isfinite(v)) return ValueProblem{where, fmt::format("= {} is not a finite number", v)};
  if (r.contains(v)) return std::nullopt;
  return ValueProblem{where, fmt::format("= {} is out of range {}", format_value(v, q), r.text(q))};
}

std::string vec3_text(const Vec3& v, Quantity q) { return format_value(v, q); }

}  // namespace

std::string ValueProblem::message(std::string_view what) const {
  return fmt::format("{}{} {}", what, where, detail);
}

std::string dotted(std::string_view prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : fmt::format("{}.{}", prefix, name);
}

std::optional<ValueProblem> value_problem(const ParamInfo& info, const ParamValue& value) {
  switch (info.type) {
    case ParamType::kReal:
      return real_problem("", std::get<double>(value), info.quantity, info.range);
    case ParamType::kVector3: {
      const Vec3& v = std::get<Vec3>(value);
      if (!v.allFinite())
        return ValueProblem{"", fmt::format("= {} is not finite", vec3_text(v, info.quantity))};
      if (info.range.contains(v.norm())) return std::nullopt;
      return ValueProblem{
          "", fmt::format("= {} has norm {:g}, out of range {}", vec3_text(v, info.quantity),
                          v.norm(), info.range.text(info.quantity))};
    }
    case ParamType::kMatrix6: {
      const Mat6& m = std::get<Mat6>(value);
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) {
          if (!std::isfinite(m(r, c))) {
            return ValueProblem{fmt::format("[{}][{}]", r, c),
                                fmt::format("= {} is not a finite number", m(r, c))};
          }
        }
      }
      return std::nullopt;
    }
    case ParamType::kInteger: {
      const int i = std::get<int>(value);
      if (info.range.contains(i)) return std::nullopt;
      return ValueProblem{
          "", fmt::format("= {} is out of range {}", i, info.range.text(info.quantity))};
    }
    case ParamType::kChoice: {
      if (std::holds_alternative<std::string_view>(value)) return std::nullopt;
      return ValueProblem{"", fmt::format("= {} is not one of its {} choices", std::get<int>(value),
                                          info.choices.size())};
    }
    case ParamType::kWrench6: {
      const Vec6& w = std::get<Vec6>(value);
      for (int i = 0; i < 6; ++i) {
        const bool force = i < 3;
        const auto p = real_problem(fmt::format(".{}[{}]", force ? "force" : "torque", i % 3), w[i],
                                    force ? info.quantity : info.torque_quantity, info.range);
        if (p) return p;
      }
      return std::nullopt;
    }
    case ParamType::kArray5: {
      const Array5& a = std::get<Array5>(value);
      for (std::size_t i = 0; i < a.size() && i < info.elements.size(); ++i) {
        const ArrayElement& e = info.elements[i];
        const auto p = real_problem(fmt::format("[{}] ({})", i, e.name), a[i], e.quantity, e.range);
        if (p) return p;
      }
      return std::nullopt;
    }
    case ParamType::kBoolean:
    case ParamType::kUint64:
    case ParamType::kText: return std::nullopt;
  }
  return std::nullopt;
}

std::string value_text(const ParamInfo& info, const ParamValue& value) {
  return std::visit(
      [&](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, double>) return format_value(v, info.quantity);
        if constexpr (std::is_same_v<V, Vec3>) return format_value(v, info.quantity);
        if constexpr (std::is_same_v<V, Mat6>) return v.isZero() ? "zero" : "set";
        if constexpr (std::is_same_v<V, bool>) return v ? "true" : "false";
        if constexpr (std::is_same_v<V, int>) return fmt::format("{}", v);
        if constexpr (std::is_same_v<V, std::uint64_t>) return fmt::format("{}", v);
        if constexpr (std::is_same_v<V, std::string_view>) return std::string(v);
        if constexpr (std::is_same_v<V, std::string>) return v.empty() ? "none" : "'" + v + "'";
        if constexpr (std::is_same_v<V, Vec6>) {
          return fmt::format("{{force: {}, torque: {}}}",
                             format_value(Vec3(v.template head<3>()), info.quantity),
                             format_value(Vec3(v.template tail<3>()), info.torque_quantity));
        }
        if constexpr (std::is_same_v<V, Array5>) {
          std::string s;
          for (std::size_t i = 0; i < v.size(); ++i) {
            const Quantity q =
                i < info.elements.size() ? info.elements[i].quantity : Quantity::kDimensionless;
            s += (i == 0 ? "[" : ", ") + with_unit(fmt::format("{:g}", v[i]), q);
          }
          return s + "]";
        }
        return "?";
      },
      value);
}

}  // namespace smp::config
