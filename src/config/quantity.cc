#include "smp/config/quantity.h"

namespace smp {

std::string_view si_unit(Quantity q) noexcept {
  switch (q) {
    case Quantity::kDimensionless: return "";
    case Quantity::kLength: return "m";
    case Quantity::kAngle: return "rad";
    case Quantity::kTime: return "s";
    case Quantity::kFrequency: return "Hz";
    case Quantity::kVelocity: return "m/s";
    case Quantity::kAngularVelocity: return "rad/s";
    case Quantity::kForce: return "N";
    case Quantity::kTorque: return "N m";
    case Quantity::kMass: return "kg";
    case Quantity::kAcceleration: return "m/s^2";
    case Quantity::kLinearAdmittance: return "(m/s)/N";
    case Quantity::kAngularAdmittance: return "(rad/s)/(N m)";
    case Quantity::kAngularAcceleration: return "rad/s^2";
    case Quantity::kLinearStiffness: return "N/m";
    case Quantity::kAngularStiffness: return "N m/rad";
    case Quantity::kLinearDamping: return "N s/m";
    case Quantity::kAngularDamping: return "N m s/rad";
    case Quantity::kInertia: return "kg m^2";
    case Quantity::kForceRate: return "N/s";
    case Quantity::kTorqueRate: return "N m/s";
    case Quantity::kForceRandomWalk: return "N/sqrt(s)";
    case Quantity::kTorqueRandomWalk: return "N m/sqrt(s)";
    case Quantity::kVolume: return "m^3";
  }
  return "?";
}

std::string_view quantity_name(Quantity q) noexcept {
  switch (q) {
    case Quantity::kDimensionless: return "dimensionless";
    case Quantity::kLength: return "length";
    case Quantity::kAngle: return "angle";
    case Quantity::kTime: return "time";
    case Quantity::kFrequency: return "frequency";
    case Quantity::kVelocity: return "velocity";
    case Quantity::kAngularVelocity: return "angular velocity";
    case Quantity::kForce: return "force";
    case Quantity::kTorque: return "torque";
    case Quantity::kMass: return "mass";
    case Quantity::kAcceleration: return "acceleration";
    case Quantity::kLinearAdmittance: return "linear admittance";
    case Quantity::kAngularAdmittance: return "angular admittance";
    case Quantity::kAngularAcceleration: return "angular acceleration";
    case Quantity::kLinearStiffness: return "linear stiffness";
    case Quantity::kAngularStiffness: return "angular stiffness";
    case Quantity::kLinearDamping: return "linear damping";
    case Quantity::kAngularDamping: return "angular damping";
    case Quantity::kInertia: return "inertia";
    case Quantity::kForceRate: return "force rate";
    case Quantity::kTorqueRate: return "torque rate";
    case Quantity::kForceRandomWalk: return "force random walk";
    case Quantity::kTorqueRandomWalk: return "torque random walk";
    case Quantity::kVolume: return "volume";
  }
  return "?";
}

}  // namespace smp
