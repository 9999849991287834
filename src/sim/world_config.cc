#include "smp/sim/world_config.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "smp/config/field_reader.h"
#include "smp/sim/mjcf.h"

namespace smp::sim {
namespace {

using Q = Quantity;
constexpr Range kPositive = Range::positive();
constexpr Range kNonNegative = Range::non_negative();
constexpr Range kAny = Range::any();
constexpr Range kUnit = {0.0, 1.0, true, true};  // (0, 1)
constexpr Range at_least(double lo) {
  return Range::closed(lo, std::numeric_limits<double>::infinity());
}

const std::array<ParamSpec<geometry::PartConfig>, 5>& part_fields() {
  using P = geometry::PartConfig;
  static const std::array<ParamSpec<P>, 5> t{
      choice<&P::kind>("kind",
                       "dsub (section dsub:), round_peg (round_peg:), rect_peg (rect_peg:) or "
                       "mjcf (mjcf:, your own part)"),
      real("mass", &P::mass, Q::kMass, kPositive, "the part in the gripper"),
      real("friction", &P::friction, Q::kDimensionless, kNonNegative,
           "Coulomb coefficient of every contact"),
      real("wall_thickness", &P::wall_thickness, Q::kLength, kPositive,
           "the fixture's walls, normal to each wall"),
      real("base_thickness", &P::base_thickness, Q::kLength, kPositive,
           "the fixture's base below a blind hole's floor, on the table"),
  };
  return t;
}

const std::array<ParamSpec<geometry::DsubConfig>, 6>& dsub_fields() {
  using P = geometry::DsubConfig;
  static const std::array<ParamSpec<P>, 6> t{
      choice<&P::shell>("shell",
                        "shell size, standard density: E (DE-9), A (DA-15), B (DB-25), C (DC-37) "
                        "or D (DD-50)"),
      real("clearance", &P::clearance, Q::kLength, Range::open_closed(0, 2e-3),
           "total: cavity minus plug across each pair of walls"),
      real("depth", &P::depth, Q::kLength, kPositive,
           "cavity depth from the mating face to its floor"),
      real("pin_force_per_contact", &P::pin_force_per_contact, Q::kForce, kNonNegative,
           "socket fingers' Coulomb friction on each pin (0: off)"),
      real("pin_engagement_length", &P::pin_engagement_length, Q::kLength, kNonNegative,
           "the last part of the stroke over which the pins rub; at most depth"),
      real("pin_friction_stiffness", &P::pin_friction_stiffness, Q::kLinearStiffness, kPositive,
           "pre-sliding stiffness of the pins' friction"),
  };
  return t;
}

// The fields every peg kind has, in its own table (their defaults are the kind's).
template <class P>
std::array<ParamSpec<P>, 5> chamfer_and_hole_fields() {
  return {
      real("hole_chamfer_width", &P::hole_chamfer_width, Q::kLength, kNonNegative,
           "on the hole's edge, across the mating face (0: none)"),
      real("hole_chamfer_angle", &P::hole_chamfer_angle, Q::kAngle,
           Range::open_closed(0, 80 * kDegree), "of the hole's chamfer, from the hole's axis"),
      real("peg_chamfer_width", &P::peg_chamfer_width, Q::kLength, kNonNegative,
           "on the peg's tip, across its tip face (0: none)"),
      real("peg_chamfer_angle", &P::peg_chamfer_angle, Q::kAngle,
           Range::open_closed(0, 80 * kDegree), "of the peg's chamfer, from the peg's axis"),
      boolean("through", &P::through,
              "a through hole (the fixture stands clear of the table) or a blind one"),
  };
}

template <class P, std::size_t N, std::size_t M>
std::array<ParamSpec<P>, N + M> joined(const std::array<ParamSpec<P>, N>& a,
                                       const std::array<ParamSpec<P>, M>& b) {
  std::array<ParamSpec<P>, N + M> out;
  std::copy(a.begin(), a.end(), out.begin());
  std::copy(b.begin(), b.end(), out.begin() + N);
  return out;
}

const std::array<ParamSpec<geometry::RoundPegConfig>, 9>& round_peg_fields() {
  using P = geometry::RoundPegConfig;
  static const std::array<ParamSpec<P>, 9> t = joined(
      std::array<ParamSpec<P>, 4>{
          real("diameter", &P::diameter, Q::kLength, Range::open_closed(0, 0.2), "of the peg"),
          real("clearance", &P::clearance, Q::kLength, Range::open_closed(0, 2e-3),
               "total: the hole's diameter minus the peg's"),
          real("depth", &P::depth, Q::kLength, kPositive,
               "of the hole below the mating face: where the seated tip is"),
          real("length", &P::length, Q::kLength, kPositive,
               "of the peg, from its tip to its top; the gripper holds its top"),
      },
      chamfer_and_hole_fields<P>());
  return t;
}

const std::array<ParamSpec<geometry::RectPegConfig>, 10>& rect_peg_fields() {
  using P = geometry::RectPegConfig;
  static const std::array<ParamSpec<P>, 10> t = joined(
      std::array<ParamSpec<P>, 5>{
          real("width", &P::width, Q::kLength, Range::open_closed(0, 0.2),
               "of the peg along the hole's x"),
          real("length", &P::length, Q::kLength, Range::open_closed(0, 0.2),
               "of the peg along the hole's y"),
          real("clearance", &P::clearance, Q::kLength, Range::open_closed(0, 2e-3),
               "total: the hole minus the peg across each pair of walls"),
          real("depth", &P::depth, Q::kLength, kPositive,
               "of the hole below the mating face: where the seated tip is"),
          real("height", &P::height, Q::kLength, kPositive,
               "of the peg, from its tip to its top; the gripper holds its top"),
      },
      chamfer_and_hole_fields<P>());
  return t;
}

const std::array<ParamSpec<geometry::MjcfPartConfig>, 9>& mjcf_fields() {
  using P = geometry::MjcfPartConfig;
  static const std::array<ParamSpec<P>, 9> t{
      text("file", &P::file, "the MJCF file of the plug and the fixture (relative: to this file)",
           true),
      text("fixture_file", &P::fixture_file, "the fixture's MJCF file, if not `file`"),
      text("plug_body", &P::plug_body, "the plug: this body and the bodies below it"),
      text("fixture_body", &P::fixture_body, "the fixture: this body and the bodies below it"),
      text("tip_site", &P::tip_site,
           "on the plug: the tool point, z along the plug away from its tip"),
      text("mating_site", &P::mating_site, "on the fixture: the hole's mouth, z out of the hole"),
      text("grasp_site", &P::grasp_site,
           "on the plug: the jaws' centre (not given: the plug's centre of mass)"),
      real("depth", &P::depth, Q::kLength, kNonNegative,
           "seated: the tip site this far below the mating site (more than 0)", true),
      real("hole_radius", &P::hole_radius, Q::kLength, kNonNegative,
           "ground truth counts a depth only within this of the hole's axis (more than 0)", true),
  };
  return t;
}

const std::array<ParamSpec<ReceptacleConfig>, 5>& receptacle_fields() {
  using P = ReceptacleConfig;
  static const std::array<ParamSpec<P>, 5> t{
      real("x", &P::x, Q::kLength, kAny, "centre of the mating face, task frame"),
      real("y", &P::y, Q::kLength, kAny, "centre of the mating face, task frame"),
      real("yaw", &P::yaw, Q::kAngle, kAny,
           "about task z; 0: the hole's x axis (a D-sub's long axis) along task x"),
      real("tilt_x", &P::tilt_x, Q::kAngle, Range::closed(-0.1, 0.1),
           "after the yaw, about task x, about the mating face's centre: a fixture out of true"),
      real("tilt_y", &P::tilt_y, Q::kAngle, Range::closed(-0.1, 0.1),
           "then about task y"),
  };
  return t;
}

const std::array<ParamSpec<PlugStartConfig>, 4>& start_fields() {
  using P = PlugStartConfig;
  static const std::array<ParamSpec<P>, 4> t{
      vector3("position", &P::position, Q::kLength, kAny,
              "commanded tool point from the centre of the mating face, task axes"),
      vector3("rotation", &P::rotation, Q::kAngle, kAny,
              "rotation vector of the tool from upright, task frame"),
      vector3("position_error", &P::position_error, Q::kLength, kAny,
              "added to position, unknown to the skill, task frame"),
      vector3("rotation_error", &P::rotation_error, Q::kAngle, kAny,
              "rotation vector applied after rotation, unknown to the skill, task frame"),
  };
  return t;
}

const std::array<ParamSpec<SensorConfig>, 7>& sensor_fields() {
  using P = SensorConfig;
  static const std::array<ParamSpec<P>, 7> t{
      wrench6("bias", &P::bias, Q::kForce, Q::kTorque, kAny, "constant offset, tool frame"),
      wrench6("drift_rate", &P::drift_rate, Q::kForceRate, Q::kTorqueRate, kAny,
              "linear ramp of the offset"),
      wrench6("drift_walk", &P::drift_walk, Q::kForceRandomWalk, Q::kTorqueRandomWalk, kNonNegative,
              "random-walk intensity of the offset"),
      wrench6("noise_std", &P::noise_std, Q::kForce, Q::kTorque, kNonNegative,
              "white Gaussian noise per sample (standard deviation)"),
      real("force_resolution", &P::force_resolution, Q::kForce, kNonNegative,
           "quantization step of the force channels (0: none)"),
      real("torque_resolution", &P::torque_resolution, Q::kTorque, kNonNegative,
           "quantization step of the torque channels (0: none)"),
      real("sample_rate", &P::sample_rate, Q::kFrequency, kPositive,
           "samples held between (zero-order hold)"),
  };
  return t;
}

const std::array<ParamSpec<GraspConfig>, 10>& grasp_fields() {
  using P = GraspConfig;
  static const std::array<ParamSpec<P>, 10> t{
      choice<&P::kind>("kind",
                       "rigid, or compliant: 3 slide + 3 hinge springs and a friction hold"),
      real("linear_stiffness", &P::linear_stiffness, Q::kLinearStiffness, kPositive,
           "each of the 3 slide springs (gripper frame)"),
      real("angular_stiffness", &P::angular_stiffness, Q::kAngularStiffness, kPositive,
           "each of the 3 hinge springs about the grasp point"),
      real("linear_damping", &P::linear_damping, Q::kLinearDamping, kNonNegative, "each slide"),
      real("angular_damping", &P::angular_damping, Q::kAngularDamping, kNonNegative, "each hinge"),
      real("hinge_armature", &P::hinge_armature, Q::kInertia, kNonNegative,
           "added rotor inertia of each hinge (stabilises)"),
      real("slip_force", &P::slip_force, Q::kForce, kPositive,
           "past this norm of the slide spring forces the part slides in the jaws"),
      real("slip_torque", &P::slip_torque, Q::kTorque, kPositive,
           "past this norm of the hinge spring torques the part turns in the jaws"),
      real("gripper_mass", &P::gripper_mass, Q::kMass, kPositive,
           "the sensor's tool plate and the gripper, below the sensor"),
      real("sensor_to_grasp", &P::sensor_to_grasp, Q::kLength, kPositive,
           "from the sensor's measuring point down to the jaw centre"),
  };
  return t;
}

// MuJoCo's solimp: the impedance of a soft constraint as a function of its violation.
constexpr std::array<ArrayElement, 5> kSolimp{{
    {"dmin", Q::kDimensionless, kUnit},
    {"dmax", Q::kDimensionless, kUnit},
    {"width", Q::kLength, kPositive},
    {"midpoint", Q::kDimensionless, kUnit},
    {"power", Q::kDimensionless, at_least(1)},
}};

const std::array<ParamSpec<ServoConfig>, 10>& servo_fields() {
  using P = ServoConfig;
  static const std::array<ParamSpec<P>, 10> t{
      real("flange_mass", &P::flange_mass, Q::kMass, kPositive,
           "the free flange body the servo drives"),
      real("weld_timeconst", &P::weld_timeconst, Q::kTime, kPositive,
           "solref time constant of the weld from the servo's target to the flange"),
      real("weld_dampratio", &P::weld_dampratio, Q::kDimensionless, kPositive,
           "solref damping ratio of that weld"),
      array5("weld_solimp", &P::weld_solimp, kSolimp, "solimp of that weld"),
      real("flange_to_sensor", &P::flange_to_sensor, Q::kLength, kPositive,
           "from the flange face down to the sensor's measuring point"),
      real("max_linear_velocity", &P::max_linear_velocity, Q::kVelocity, kPositive,
           "norm of the commanded linear velocity"),
      real("max_angular_velocity", &P::max_angular_velocity, Q::kAngularVelocity, kPositive,
           "norm of the commanded angular velocity"),
      real("max_linear_acceleration", &P::max_linear_acceleration, Q::kAcceleration, kPositive,
           "of the commanded velocity"),
      real("max_angular_acceleration", &P::max_angular_acceleration, Q::kAngularAcceleration,
           kPositive, "of the commanded angular velocity"),
      real("dead_time", &P::dead_time, Q::kTime, Range::closed(0, 0.1),
           "the controller's latency from a written reference to the servo acting on it"),
  };
  return t;
}

const std::array<ParamSpec<ArmConfig>, 7>& arm_fields() {
  using P = ArmConfig;
  static const std::array<ParamSpec<P>, 7> t{
      vector3("base_position", &P::base_position, Q::kLength, kAny,
              "the arm's base frame origin (the shoulder), task frame"),
      real("base_yaw", &P::base_yaw, Q::kAngle, Range::closed(-kPi, kPi),
           "the base frame's x axis about task z, from task x"),
      real("joint_bandwidth", &P::joint_bandwidth, Q::kFrequency, Range::open_closed(0, 100),
           "natural frequency of each joint's PD servo"),
      real("joint_damping_ratio", &P::joint_damping_ratio, Q::kDimensionless,
           Range::open_closed(0, 10), "damping ratio of each joint's PD servo"),
      real("singular_manipulability", &P::singular_manipulability, Q::kVolume, Range::positive(),
           "the resolved rate damps its least squares below this manipulability (the magnitude "
           "of det J)"),
      real("max_damping", &P::max_damping, Q::kLength, Range::positive(),
           "the damping lambda at a singular pose (det J = 0), ramped from 0 at "
           "singular_manipulability"),
      real("limit_deceleration", &P::limit_deceleration, Q::kAngularAcceleration,
           Range::non_negative(),
           "a joint slows toward a position limit as if braking with this, so that its servo "
           "stops it there (0: an instant stop at the limit)"),
  };
  return t;
}

const std::array<ParamSpec<PhysicsConfig>, 10>& physics_fields() {
  using P = PhysicsConfig;
  static const std::array<ParamSpec<P>, 10> t{
      real("control_period", &P::control_period, Q::kTime, kPositive,
           "one advance() of the lockstep runner"),
      real("timestep", &P::timestep, Q::kTime, kPositive,
           "physics step; control_period must be a whole number of them"),
      real("gravity", &P::gravity, Q::kAcceleration, kNonNegative, "along task -z"),
      array5("contact_solimp", &P::contact_solimp, kSolimp, "solimp of every contact"),
      real("contact_timeconst", &P::contact_timeconst, Q::kTime, kNonNegative,
           "solref time constant of every contact (0: twice the step)"),
      real("contact_dampratio", &P::contact_dampratio, Q::kDimensionless, kPositive,
           "solref damping ratio of every contact"),
      integer("solver_iterations", &P::solver_iterations, at_least(1), "Newton iterations at most"),
      real("solver_tolerance", &P::solver_tolerance, Q::kDimensionless, kPositive,
           "relative cost improvement that stops the solver"),
      integer("max_constraints", &P::max_constraints, at_least(100),
              "MuJoCo's njmax: constraint rows allocated once"),
      integer("max_contacts", &P::max_contacts, at_least(20),
              "MuJoCo's nconmax: contacts allocated once"),
  };
  return t;
}

const std::array<ParamSpec<TruthConfig>, 2>& truth_fields() {
  using P = TruthConfig;
  static const std::array<ParamSpec<P>, 2> t{
      real("seated_depth_tolerance", &P::seated_depth_tolerance, Q::kLength, kPositive,
           "seated: within this of the full depth"),
      real("seated_tilt_tolerance", &P::seated_tilt_tolerance, Q::kAngle, kPositive,
           "and the plug's axis within this of the cavity's"),
  };
  return t;
}

}  // namespace

int substeps(const PhysicsConfig& p) noexcept {
  return static_cast<int>(std::lround(p.control_period / p.timestep));
}

double contact_timeconst(const PhysicsConfig& p) noexcept {
  return p.contact_timeconst > 0.0 ? p.contact_timeconst : 2.0 * p.timestep;
}

const std::vector<config::Section<WorldConfig>>& world_sections() {
  using W = WorldConfig;
  using config::section;
  static const std::vector<config::Section<W>> sections{
      section("part", "the part in the gripper and its fixture (what every kind has)", &W::part,
              part_fields()),
      section("dsub", "a D-sub plug and its receptacle (part.kind: dsub)", &W::dsub, dsub_fields()),
      section("round_peg", "a round peg and its hole (part.kind: round_peg)", &W::round_peg,
              round_peg_fields()),
      section("rect_peg", "a rectangular peg and its hole (part.kind: rect_peg)", &W::rect_peg,
              rect_peg_fields()),
      section("mjcf", "your own plug and fixture, from an MJCF file (part.kind: mjcf)", &W::mjcf,
              mjcf_fields()),
      section("receptacle", "where the receptacle stands on the table", &W::receptacle,
              receptacle_fields()),
      section("start", "where the plug starts, and the pose error the robot does not know about",
              &W::start, start_fields()),
      section("sensor",
              "the force/torque sensor's errors, tool frame about the tool point (`model: "
              "lord_15_50` or `model: ur_eseries` first sets them to that preset; `ideal`, the "
              "default, to none)",
              &W::sensor, sensor_fields()),
      section("grasp", "how the gripper holds the plug", &W::grasp, grasp_fields()),
      section("servo", "the robot's velocity servo", &W::servo, servo_fields()),
      section("arm",
              "an arm (robot: puma560 or ur5e; the defaults are the PUMA 560's, and robot: ur5e "
              "sets the base to [-0.6, -0.14, 0] m, yaw 180 deg)",
              &W::arm, arm_fields()),
      section("physics", "the simulation's step and contact model", &W::physics, physics_fields()),
      section("truth", "ground truth thresholds (never seen by a skill)", &W::truth,
              truth_fields()),
      section("supervisor", "the robot's safety envelope (smp::Supervisor)", &W::supervisor,
              supervisor_limit_fields()),
  };
  return sections;
}

std::vector<config::FieldProblem> world_rule_problems(const WorldConfig& c) {
  std::vector<config::FieldProblem> out;
  const geometry::DsubConfig& k = c.dsub;
  if (c.part.kind == geometry::PartKind::kDsub && k.pin_engagement_length > k.depth) {
    out.push_back({"dsub.pin_engagement_length",
                   fmt::format("dsub.pin_engagement_length = {} must be <= dsub.depth = {}",
                               format_value(k.pin_engagement_length, Q::kLength),
                               format_value(k.depth, Q::kLength))});
  }
  const PhysicsConfig& p = c.physics;
  const int n = substeps(p);
  if (n < 1 || std::abs(n * p.timestep - p.control_period) > 1e-9 * p.control_period) {
    out.push_back(
        {"physics.timestep", fmt::format("physics.timestep = {} must be a whole fraction of "
                                         "physics.control_period = {}",
                                         format_value(p.timestep, Q::kTime),
                                         format_value(p.control_period, Q::kTime))});
  }
  for (config::FieldProblem& s : limit_rule_problems(c.supervisor)) out.push_back(std::move(s));
  // The part's own fields must make a fitting pair (a chamfer narrower than the wall, a peg
  // longer than its hole): the geometry's builder says which field, first in its message.
  try {
    make_part_geometry(c);
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    std::string first = message.substr(0, message.find_first_of(" ("));
    if (first.ends_with(':')) first.pop_back();
    const std::string section(
        ChoiceNames<geometry::PartKind>::names[static_cast<std::size_t>(c.part.kind)]);
    out.push_back({first.find('.') != std::string::npos ? first : section, message});
  }
  return out;
}

void validate(const WorldConfig& c) {
  for (const config::Section<WorldConfig>& s : world_sections()) {
    if (const auto problem = s.check(c)) throw std::invalid_argument(problem->message);
  }
  const auto rules = world_rule_problems(c);
  if (!rules.empty()) throw std::invalid_argument(rules.front().message);
}

}  // namespace smp::sim
