#include "smp/sim/world_config.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace smp::sim {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& rule, double value) {
  std::ostringstream os;
  os << field << " must be " << rule << ", is " << value;
  throw std::invalid_argument(os.str());
}

void positive(const char* field, double v, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v)) fail(field, std::string("> 0 ") + unit, v);
}
void non_negative(const char* field, double v, const char* unit) {
  if (!(v >= 0.0) || !std::isfinite(v)) fail(field, std::string(">= 0 ") + unit, v);
}
void finite(const char* field, const Vec3& v) {
  if (!v.allFinite()) fail(field, "finite", v.norm());
}
void non_negative(const char* field, const Vec6& v) {
  if (!v.allFinite() || (v.array() < 0.0).any()) fail(field, ">= 0 in every axis", v.minCoeff());
}
void solimp(const char* field, const std::array<double, 5>& s) {
  if (!(s[0] > 0.0 && s[0] < 1.0) || !(s[1] > 0.0 && s[1] < 1.0))
    fail(field, "dmin, dmax in (0, 1)", s[0] > 0.0 && s[0] < 1.0 ? s[1] : s[0]);
  if (!(s[2] > 0.0)) fail(field, "width > 0 m", s[2]);
  if (!(s[3] > 0.0 && s[3] < 1.0)) fail(field, "midpoint in (0, 1)", s[3]);
  if (!(s[4] >= 1.0)) fail(field, "power >= 1", s[4]);
}

}  // namespace

int substeps(const PhysicsConfig& p) noexcept {
  return static_cast<int>(std::lround(p.control_period / p.timestep));
}

double contact_timeconst(const PhysicsConfig& p) noexcept {
  return p.contact_timeconst > 0.0 ? p.contact_timeconst : 2.0 * p.timestep;
}

void validate(const WorldConfig& c) {
  const ConnectorConfig& k = c.connector;
  positive("connector.clearance", k.clearance, "m");
  if (k.clearance > 2e-3) fail("connector.clearance", "<= 2e-3 m", k.clearance);
  positive("connector.engagement_depth", k.engagement_depth, "m");
  positive("connector.wall_thickness", k.wall_thickness, "m");
  positive("connector.base_thickness", k.base_thickness, "m");
  non_negative("connector.pin_force_per_contact", k.pin_force_per_contact, "N");
  non_negative("connector.pin_engagement_length", k.pin_engagement_length, "m");
  if (k.pin_engagement_length > k.engagement_depth)
    fail("connector.pin_engagement_length", "<= connector.engagement_depth",
         k.pin_engagement_length);
  positive("connector.pin_friction_stiffness", k.pin_friction_stiffness, "N/m");
  positive("connector.plug_mass", k.plug_mass, "kg");
  non_negative("connector.friction", k.friction, "");

  if (!std::isfinite(c.receptacle.x) || !std::isfinite(c.receptacle.y) ||
      !std::isfinite(c.receptacle.yaw))
    fail("receptacle", "finite", c.receptacle.x + c.receptacle.y + c.receptacle.yaw);
  finite("start.position", c.start.position);
  finite("start.rotation", c.start.rotation);
  finite("start.position_error", c.start.position_error);
  finite("start.rotation_error", c.start.rotation_error);

  const SensorConfig& s = c.sensor;
  if (!s.bias.allFinite()) fail("sensor.bias", "finite", s.bias.norm());
  if (!s.drift_rate.allFinite()) fail("sensor.drift_rate", "finite", s.drift_rate.norm());
  non_negative("sensor.drift_walk", s.drift_walk);
  non_negative("sensor.noise_std", s.noise_std);
  non_negative("sensor.force_resolution", s.force_resolution, "N");
  non_negative("sensor.torque_resolution", s.torque_resolution, "N m");
  positive("sensor.sample_rate", s.sample_rate, "Hz");

  const GraspConfig& g = c.grasp;
  positive("grasp.linear_stiffness", g.linear_stiffness, "N/m");
  positive("grasp.angular_stiffness", g.angular_stiffness, "N m/rad");
  non_negative("grasp.linear_damping", g.linear_damping, "N s/m");
  non_negative("grasp.angular_damping", g.angular_damping, "N m s/rad");
  non_negative("grasp.hinge_armature", g.hinge_armature, "kg m^2");
  positive("grasp.slip_force", g.slip_force, "N");
  positive("grasp.slip_torque", g.slip_torque, "N m");
  positive("grasp.gripper_mass", g.gripper_mass, "kg");
  positive("grasp.sensor_to_grasp", g.sensor_to_grasp, "m");

  const ServoConfig& v = c.servo;
  positive("servo.flange_mass", v.flange_mass, "kg");
  positive("servo.weld_timeconst", v.weld_timeconst, "s");
  positive("servo.weld_dampratio", v.weld_dampratio, "");
  solimp("servo.weld_solimp", v.weld_solimp);
  positive("servo.flange_to_sensor", v.flange_to_sensor, "m");
  positive("servo.max_linear_velocity", v.max_linear_velocity, "m/s");
  positive("servo.max_angular_velocity", v.max_angular_velocity, "rad/s");
  positive("servo.max_linear_acceleration", v.max_linear_acceleration, "m/s^2");
  positive("servo.max_angular_acceleration", v.max_angular_acceleration, "rad/s^2");

  const PhysicsConfig& p = c.physics;
  positive("physics.control_period", p.control_period, "s");
  positive("physics.timestep", p.timestep, "s");
  const int n = substeps(p);
  if (n < 1 || std::abs(n * p.timestep - p.control_period) > 1e-9 * p.control_period)
    fail("physics.timestep", "a whole fraction of physics.control_period", p.timestep);
  non_negative("physics.gravity", p.gravity, "m/s^2");
  solimp("physics.contact_solimp", p.contact_solimp);
  non_negative("physics.contact_timeconst", p.contact_timeconst, "s");
  positive("physics.contact_dampratio", p.contact_dampratio, "");
  if (p.solver_iterations < 1) fail("physics.solver_iterations", ">= 1", p.solver_iterations);
  positive("physics.solver_tolerance", p.solver_tolerance, "");
  if (p.max_constraints < 100) fail("physics.max_constraints", ">= 100", p.max_constraints);
  if (p.max_contacts < 20) fail("physics.max_contacts", ">= 20", p.max_contacts);

  positive("truth.seated_depth_tolerance", c.truth.seated_depth_tolerance, "m");
  positive("truth.seated_tilt_tolerance", c.truth.seated_tilt_tolerance, "rad");
  smp::validate(c.supervisor);
}

}  // namespace smp::sim
