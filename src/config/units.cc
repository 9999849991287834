#include "smp/config/units.h"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

#include "smp/diagnostics/diagnostics.h"

namespace smp {
namespace {

struct Unit {
  std::string_view name;  // as written, spaces removed ("Nm" also covers "N m")
  Quantity quantity;
  double to_si;           // SI value of one unit
};

constexpr double kDeg = std::numbers::pi / 180.0;

// Spaces are removed from a unit before lookup, so "N m" and "N*m" are listed without them.
// clang-format off
constexpr std::array kUnits{
    Unit{"m", Quantity::kLength, 1.0},          Unit{"cm", Quantity::kLength, 1e-2},
    Unit{"mm", Quantity::kLength, 1e-3},        Unit{"um", Quantity::kLength, 1e-6},
    Unit{"rad", Quantity::kAngle, 1.0},         Unit{"mrad", Quantity::kAngle, 1e-3},
    Unit{"deg", Quantity::kAngle, kDeg},        Unit{"s", Quantity::kTime, 1.0},
    Unit{"ms", Quantity::kTime, 1e-3},          Unit{"min", Quantity::kTime, 60.0},
    Unit{"Hz", Quantity::kFrequency, 1.0},      Unit{"kHz", Quantity::kFrequency, 1e3},
    Unit{"m/s", Quantity::kVelocity, 1.0},      Unit{"cm/s", Quantity::kVelocity, 1e-2},
    Unit{"mm/s", Quantity::kVelocity, 1e-3},    Unit{"rad/s", Quantity::kAngularVelocity, 1.0},
    Unit{"deg/s", Quantity::kAngularVelocity, kDeg},
    Unit{"N", Quantity::kForce, 1.0},           Unit{"mN", Quantity::kForce, 1e-3},
    Unit{"kN", Quantity::kForce, 1e3},          Unit{"Nm", Quantity::kTorque, 1.0},
    Unit{"N*m", Quantity::kTorque, 1.0},        Unit{"Nmm", Quantity::kTorque, 1e-3},
    Unit{"N*mm", Quantity::kTorque, 1e-3},      Unit{"kg", Quantity::kMass, 1.0},
    Unit{"g", Quantity::kMass, 1e-3},           Unit{"m/s^2", Quantity::kAcceleration, 1.0},
    Unit{"mm/s^2", Quantity::kAcceleration, 1e-3},
    Unit{"(m/s)/N", Quantity::kLinearAdmittance, 1.0},
    Unit{"m/s/N", Quantity::kLinearAdmittance, 1.0},
    Unit{"(mm/s)/N", Quantity::kLinearAdmittance, 1e-3},
    Unit{"mm/s/N", Quantity::kLinearAdmittance, 1e-3},
    Unit{"(rad/s)/(Nm)", Quantity::kAngularAdmittance, 1.0},
    Unit{"(rad/s)/(N*m)", Quantity::kAngularAdmittance, 1.0},
    Unit{"rad/s/Nm", Quantity::kAngularAdmittance, 1.0},
    Unit{"(deg/s)/(Nm)", Quantity::kAngularAdmittance, kDeg},
    Unit{"deg/s/Nm", Quantity::kAngularAdmittance, kDeg},
    Unit{"%", Quantity::kDimensionless, 1e-2},
    Unit{"rad/s^2", Quantity::kAngularAcceleration, 1.0},
    Unit{"deg/s^2", Quantity::kAngularAcceleration, kDeg},
    Unit{"N/m", Quantity::kLinearStiffness, 1.0},
    Unit{"N/mm", Quantity::kLinearStiffness, 1e3},
    Unit{"Nm/rad", Quantity::kAngularStiffness, 1.0},
    Unit{"N*m/rad", Quantity::kAngularStiffness, 1.0},
    Unit{"Nm/deg", Quantity::kAngularStiffness, 1.0 / kDeg},
    Unit{"Ns/m", Quantity::kLinearDamping, 1.0},
    Unit{"N*s/m", Quantity::kLinearDamping, 1.0},
    Unit{"Nms/rad", Quantity::kAngularDamping, 1.0},
    Unit{"N*m*s/rad", Quantity::kAngularDamping, 1.0},
    Unit{"kgm^2", Quantity::kInertia, 1.0},
    Unit{"kg*m^2", Quantity::kInertia, 1.0},
    Unit{"N/s", Quantity::kForceRate, 1.0},
    Unit{"mN/s", Quantity::kForceRate, 1e-3},
    Unit{"Nm/s", Quantity::kTorqueRate, 1.0},
    Unit{"N*m/s", Quantity::kTorqueRate, 1.0},
    Unit{"N/sqrt(s)", Quantity::kForceRandomWalk, 1.0},
    Unit{"mN/sqrt(s)", Quantity::kForceRandomWalk, 1e-3},
    Unit{"Nm/sqrt(s)", Quantity::kTorqueRandomWalk, 1.0},
    Unit{"N*m/sqrt(s)", Quantity::kTorqueRandomWalk, 1.0},
    Unit{"m^3", Quantity::kVolume, 1.0},
    Unit{"cm^3", Quantity::kVolume, 1e-6},
};
// clang-format on

std::string squeeze(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c != ' ' && c != '\t') out += c;
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::vector<std::string> units_of(Quantity q) {
  std::vector<std::string> out;
  const std::string si(si_unit(q));
  if (!si.empty()) out.push_back(squeeze(si) == "Nm" ? "N m" : si);
  for (const Unit& u : kUnits) {
    if (u.quantity == q && u.to_si == 1.0 && squeeze(si) == u.name) continue;
    if (u.quantity == q) out.emplace_back(u.name);
  }
  return out;
}

std::string example_of(Quantity q) {
  switch (q) {
    case Quantity::kDimensionless: return "'0.95'";
    case Quantity::kLength: return "'16 mm'";
    case Quantity::kAngle: return "'2 deg'";
    case Quantity::kTime: return "'50 ms'";
    case Quantity::kFrequency: return "'0.7 Hz'";
    case Quantity::kVelocity: return "'5 mm/s'";
    case Quantity::kAngularVelocity: return "'3 deg/s'";
    case Quantity::kForce: return "'4 N'";
    case Quantity::kTorque: return "'0.2 N m'";
    case Quantity::kMass: return "'50 g'";
    case Quantity::kAcceleration: return "'9.81 m/s^2'";
    case Quantity::kLinearAdmittance: return "'2 mm/s/N'";
    case Quantity::kAngularAdmittance: return "'0.05 rad/s/Nm'";
    case Quantity::kAngularAcceleration: return "'50 rad/s^2'";
    case Quantity::kLinearStiffness: return "'2e4 N/m'";
    case Quantity::kAngularStiffness: return "'20 N m/rad'";
    case Quantity::kLinearDamping: return "'10 N s/m'";
    case Quantity::kAngularDamping: return "'0.05 N m s/rad'";
    case Quantity::kInertia: return "'2e-4 kg m^2'";
    case Quantity::kForceRate: return "'0.01 N/s'";
    case Quantity::kTorqueRate: return "'1e-4 N m/s'";
    case Quantity::kForceRandomWalk: return "'0.002 N/sqrt(s)'";
    case Quantity::kTorqueRandomWalk: return "'1e-4 N m/sqrt(s)'";
    case Quantity::kVolume: return "'0.002 m^3'";
  }
  return "''";
}

// "a velocity", "an angle"
std::string a_quantity(Quantity q) {
  const std::string name(quantity_name(q));
  return (std::string("aeiou").find(name[0]) != std::string::npos ? "an " : "a ") + name;
}

QuantityParse parse_quantity(std::string_view text, Quantity expected) {
  const std::string_view t = trim(text);
  double number = 0.0;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  if (!t.empty() && *begin == '+') ++begin;  // from_chars refuses a leading '+'
  const auto [rest, ec] = std::from_chars(begin, end, number);
  if (ec != std::errc() || t.empty()) {
    return {0.0, fmt::format("expected {} such as {}, got '{}'", a_quantity(expected),
                             example_of(expected), std::string(t))};
  }
  if (!std::isfinite(number)) {
    return {0.0, fmt::format("'{}' is not a finite number", std::string(t))};
  }
  const std::string unit = squeeze(std::string_view(rest, static_cast<std::size_t>(end - rest)));
  if (unit.empty()) return {number, {}};  // a bare number is SI
  for (const Unit& u : kUnits) {
    if (u.name != unit) continue;
    if (u.quantity != expected) {
      return {0.0, fmt::format("expected {} such as {}, got {} ('{}')", a_quantity(expected),
                               example_of(expected), a_quantity(u.quantity), std::string(t))};
    }
    return {number * u.to_si, {}};
  }
  const std::vector<std::string> accepted = units_of(expected);
  std::string hint = did_you_mean(unit, accepted);
  if (hint.empty()) {
    hint = accepted.empty() ? "; " + a_quantity(expected) + " takes no unit"
                            : "; " + a_quantity(expected) + " takes " + one_of(accepted);
  }
  return {0.0, fmt::format("unknown unit '{}'{}", unit, hint)};
}

}  // namespace smp
