#pragma once
// Physical quantities a parameter can have, each with its SI unit (what a bare number means).
#include <string_view>

namespace smp {

enum class Quantity {
  kDimensionless,        // 1
  kLength,               // m
  kAngle,                // rad
  kTime,                 // s
  kFrequency,            // Hz
  kVelocity,             // m/s
  kAngularVelocity,      // rad/s
  kForce,                // N
  kTorque,               // N m
  kMass,                 // kg
  kAcceleration,         // m/s^2
  kLinearAdmittance,     // (m/s)/N, force to velocity gain
  kAngularAdmittance,    // (rad/s)/(N m), torque to angular velocity gain
  kAngularAcceleration,  // rad/s^2
  kLinearStiffness,      // N/m
  kAngularStiffness,     // N m/rad
  kLinearDamping,        // N s/m
  kAngularDamping,       // N m s/rad
  kInertia,              // kg m^2, moment of inertia
  kForceRate,            // N/s, a force's drift
  kTorqueRate,           // N m/s, a torque's drift
  kForceRandomWalk,      // N/sqrt(s), a force's random-walk intensity
  kTorqueRandomWalk,     // N m/sqrt(s), a torque's random-walk intensity
  kVolume,               // m^3; also a 6-joint arm's manipulability |det J|
};

// Every quantity, in enum order (kDimensionless first).
inline constexpr Quantity kAllQuantities[] = {
    Quantity::kDimensionless,
    Quantity::kLength,
    Quantity::kAngle,
    Quantity::kTime,
    Quantity::kFrequency,
    Quantity::kVelocity,
    Quantity::kAngularVelocity,
    Quantity::kForce,
    Quantity::kTorque,
    Quantity::kMass,
    Quantity::kAcceleration,
    Quantity::kLinearAdmittance,
    Quantity::kAngularAdmittance,
    Quantity::kAngularAcceleration,
    Quantity::kLinearStiffness,
    Quantity::kAngularStiffness,
    Quantity::kLinearDamping,
    Quantity::kAngularDamping,
    Quantity::kInertia,
    Quantity::kForceRate,
    Quantity::kTorqueRate,
    Quantity::kForceRandomWalk,
    Quantity::kTorqueRandomWalk,
    Quantity::kVolume,
};

std::string_view si_unit(Quantity q) noexcept;   // "m/s", "N", ... ("" for dimensionless)
std::string_view quantity_name(Quantity q) noexcept;  // "velocity", "force", ...

}  // namespace smp
