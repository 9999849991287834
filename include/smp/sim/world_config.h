#pragma once
// WorldConfig: everything that sets up the simulated assembly cell, as plain values with SI
// units. A world file loader fills it; the defaults are a DE-9 cell with a compliant grasp and an
// ideal sensor.
//
// Frames. Task frame: fixed in the cell, origin on the table top, z up. The receptacle (the
// fixture with the hole; for a D-sub, the receptacle connector) stands on the table with its
// hole's x axis (a D-sub's long axis) along task x, turned by `yaw` about z, and its mating
// face (the top of its walls) up; the plug (the part in the gripper) goes in along task -z.
// Tool frame: rigid with the robot's flange, origin at the tool point = the centre of the
// plug's tip face when the part sits in the gripper as grasped; its axes are the task axes when
// the tool is upright and unturned (x along the part's x, z up, away from the tip).
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include "smp/config/fields.h"
#include "smp/control/supervisor.h"
#include "smp/geometry/part_config.h"
#include "smp/robot/resolved_rate.h"
#include "smp/spatial/types.h"

namespace smp::sim {

enum class GraspKind {
  kRigid,      // the part is fixed in the gripper
  kCompliant,  // the part hangs through 3 slide + 3 hinge springs and slips past a limit
};

struct ReceptacleConfig {
  double x = 0.0;    // m, task frame, centre of the mating face
  double y = 0.0;    // m, task frame
  double yaw = 0.0;  // rad, about task z; 0: the connector's long axis along task x
  // A fixture mounted out of true: after the yaw, tilted about task x, then about task y, about
  // the centre of its mating face (the cavity's axis leaves task z; the robot is not told).
  double tilt_x = 0.0;  // rad
  double tilt_y = 0.0;  // rad
};

// Where the plug starts: the commanded start pose of the tool, then the pose error the robot does
// not know about (the tool is placed at nominal * error, and read() reports the true pose).
struct PlugStartConfig {
  // m, tool point relative to the centre of the receptacle's mating face, task axes
  Vec3 position = Vec3(0.0, 0.0, 0.01);
  Vec3 rotation = Vec3::Zero();        // rad, rotation vector of the tool from upright, task frame
  Vec3 position_error = Vec3::Zero();  // m, added to position, task frame
  Vec3 rotation_error = Vec3::Zero();  // rad, rotation vector applied after rotation, task frame
};

// The force/torque sensor's errors, all applied to the wrench in the tool frame about the tool
// point. Every default is off: an ideal sensor that samples at 1 kHz.
struct SensorConfig {
  Vec6 bias = Vec6::Zero();        // N, N m: constant offset [fx fy fz tx ty tz]
  Vec6 drift_rate = Vec6::Zero();  // N/s, N m/s: linear ramp of the offset
  Vec6 drift_walk = Vec6::Zero();  // N/sqrt(s), N m/sqrt(s): random-walk intensity of the offset
  Vec6 noise_std = Vec6::Zero();   // N, N m: white Gaussian noise per sample
  double force_resolution = 0.0;   // N, quantization step of the force channels (0: none)
  double torque_resolution = 0.0;  // N m, quantization step of the torque channels (0: none)
  double sample_rate = 1000.0;     // Hz, samples held between (zero-order hold)

  // Typical figures for a 6-axis sensor of the Lord 15/50 class (15 lbf / 50 in lbf range:
  // ~65 N, ~5.6 N m): resolution 1/80 N and 1/1600 N m, noise about two counts, offset of a few
  // counts' worth left after the controller's own bias, slow thermal drift, 500 Hz output.
  static SensorConfig lord_15_50_class() {
    SensorConfig s;
    s.bias << 0.4, -0.3, 0.8, 0.01, -0.015, 0.005;
    s.drift_walk << 0.002, 0.002, 0.003, 1e-4, 1e-4, 1e-4;
    s.noise_std << 0.025, 0.025, 0.04, 1.2e-3, 1.2e-3, 8e-4;
    s.force_resolution = 1.0 / 80.0;
    s.torque_resolution = 1.0 / 1600.0;
    s.sample_rate = 500.0;
    return s;
  }

  // The built-in force/torque sensor of a Universal Robots e-Series arm, from the UR5e's
  // datasheet: force range +-50 N, precision 3.5 N, accuracy 4.0 N; torque range +-10 N m,
  // precision 0.2 N m, accuracy 0.3 N m; read at the controller's 500 Hz. The datasheet defines
  // neither word; taken here as 2-sigma bounds of one sample (95 %):
  //  - precision (repeatability: what differs between repeated readings of the same load) is the
  //    white noise: noise_std = precision / 2 = 1.75 N, 0.1 N m on every channel;
  //  - accuracy bounds the whole error of a reading, which holds the noise: the rest, combined
  //    with it in quadrature, sqrt(accuracy^2 - precision^2) = 1.94 N, 0.224 N m (2 sigma), is
  //    an offset that repeated readings do not average away. Its 1 sigma, 0.968 N and
  //    0.112 N m, is the constant bias on each channel (signs alternating; the skill's tare
  //    removes it), and how the offset wanders after a zeroing, which the datasheet does not
  //    give, is assumed to be a random walk that reaches that 1 sigma again in 10 minutes:
  //    0.968 / sqrt(600 s) = 0.0395 N/sqrt(s), 0.00456 N m/sqrt(s).
  // The range is where these figures hold: the model does not clip there (what the sensor reads
  // past it is not in the datasheet), and a skill that pushes harder works outside them.
  // No quantization: the controller reports doubles.
  static SensorConfig ur_eseries() {
    constexpr double kForcePrecision = 3.5, kForceAccuracy = 4.0;    // N
    constexpr double kTorquePrecision = 0.2, kTorqueAccuracy = 0.3;  // N m
    constexpr double kZeroingInterval = 600.0;                       // s
    const double force_offset =
        0.5 * std::sqrt(kForceAccuracy * kForceAccuracy - kForcePrecision * kForcePrecision);  // N
    const double torque_offset = 0.5 * std::sqrt(kTorqueAccuracy * kTorqueAccuracy -
                                                 kTorquePrecision * kTorquePrecision);  // N m
    SensorConfig s;
    s.noise_std << Vec3::Constant(0.5 * kForcePrecision), Vec3::Constant(0.5 * kTorquePrecision);
    s.bias << force_offset, -force_offset, force_offset, torque_offset, -torque_offset,
        torque_offset;
    s.drift_walk << Vec3::Constant(force_offset / std::sqrt(kZeroingInterval)),
        Vec3::Constant(torque_offset / std::sqrt(kZeroingInterval));
    s.sample_rate = 500.0;
    return s;
  }
};

struct GraspConfig {
  GraspKind kind = GraspKind::kCompliant;
  double linear_stiffness = 2.0e4;  // N/m, each of the 3 slide springs (gripper frame)
  double angular_stiffness = 20.0;  // N m/rad, each of the 3 hinge springs about the grasp point
  double linear_damping = 10.0;     // N s/m, each slide (damping ratio ~0.2 with a 30 g part)
  double angular_damping = 0.05;    // N m s/rad, each hinge (damping ratio ~0.4 with the armature)
  double hinge_armature = 2.0e-4;   // kg m^2, added rotor inertia of each hinge (stabilises)
  // Friction hold: past these the part slides in the jaws (norm of the 3 slide spring forces /
  // of the 3 hinge spring torques). A 50 N pneumatic grip, friction 0.3 on two jaws.
  double slip_force = 30.0;       // N
  double slip_torque = 0.6;       // N m
  double gripper_mass = 0.3;      // kg, the sensor's tool plate and the gripper, below the sensor
  double sensor_to_grasp = 0.09;  // m, from the sensor's measuring point down to the jaw centre
};

struct ServoConfig {
  double flange_mass = 1.0;  // kg, the free flange body the servo drives
  // The weld between the servo's target and the flange (MuJoCo solref/solimp): its softness is
  // the servo's stiffness. Soft, as measured: a stiff weld makes accommodation loops ring.
  double weld_timeconst = 0.004;                                 // s
  double weld_dampratio = 1.0;                                   // 1
  std::array<double, 5> weld_solimp{0.5, 0.8, 0.001, 0.5, 2.0};  // dmin, dmax, width m, mid, power
  double flange_to_sensor = 0.03;    // m, from the flange face down to the sensor's measuring point
  double max_linear_velocity = 0.5;  // m/s, norm of the commanded linear velocity
  double max_angular_velocity = 2.0;       // rad/s, norm of the commanded angular velocity
  double max_linear_acceleration = 10.0;   // m/s^2, of the commanded velocity
  double max_angular_acceleration = 50.0;  // rad/s^2
  // The controller's latency: a reference written at t is acted on from t + dead_time (0: from
  // the next physics step). Both robots: the servo's set point and the arm's resolved rate.
  double dead_time = 0.0;  // s
};

// Which robot moves the tool (the world file's top-level `robot:`).
enum class RobotKind {
  kCartesianServo,  // an ideal cartesian velocity servo: a mocap target welded to a free flange
  kPuma560,         // the PUMA 560 arm (robot/puma560.h), resolved rate and joint servos
  kUr5e,            // the Universal Robots UR5e arm (robot/ur5e.h), the same way
};

// An arm (robot: puma560 or ur5e): where its base stands and how its joints are servoed. The
// tool's velocity and acceleration limits are the servo section's (ServoConfig). Defaults, the
// PUMA 560's: the base stands so that the default start pose is reached elbow up with the wrist
// bent (sim/arm_servo.h's seed; docs/world-files.md gives the joint angles and the
// manipulability there); ur5e() is the UR5e's, which robot: ur5e sets before the arm section is
// read. The resolved rate's damping schedule (robot/resolved_rate.h) is set here too.
struct ArmConfig {
  Vec3 base_position = Vec3(-0.71, 0.15, 0.30);  // m, task frame: the base frame's origin (the
                                                 // shoulder: joint 1's axis at joint 2's height)
  double base_yaw = 0.0;             // rad, the base frame's x about task z, from task x
  double joint_bandwidth = 25.0;     // Hz, natural frequency of each joint's PD servo
  double joint_damping_ratio = 1.0;  // 1, damping ratio of each joint's PD servo
  double singular_manipulability = ResolvedRateParams{}.w0;  // m^3, |det J| where damping starts
  double max_damping = ResolvedRateParams{}.lambda_max;      // m, lambda at |det J| = 0
  double limit_deceleration = ResolvedRateParams{}.limit_deceleration;  // rad/s^2, toward a
                                                                        // position limit

  // The UR5e's base on the table (its frame 0 is the mounting face), 0.6 m from the receptacle
  // along -x and turned a half turn (UR's DH x points away from the arm's reach), so that the
  // default start pose is reached elbow up with the wrist bent down, joint 1 near 0
  // (sim/arm_model.h's seed; docs/world-files.md gives the joint angles and the
  // manipulability there). The servo and resolved-rate fields are the PUMA 560's.
  static ArmConfig ur5e() {
    ArmConfig a;
    a.base_position = Vec3(-0.60, -0.14, 0.0);
    a.base_yaw = kPi;
    return a;
  }
};

struct PhysicsConfig {
  double control_period = 1e-3;  // s, one advance() of the lockstep runner
  // s, physics step; control_period must be a whole number of them. 0.25 ms for the compliant
  // grasp (0.5 ms lets a light part intrude 0.05 mm); a rigid grasp works at 1 ms.
  double timestep = 0.25e-3;
  double gravity = 9.81;  // m/s^2, along task -z
  // Contacts: soft-constraint impedance, and the time constant (0: twice the step, the smallest
  // MuJoCo does not clamp).
  std::array<double, 5> contact_solimp{0.95, 0.99, 0.0001, 0.5, 2.0};
  double contact_timeconst = 0.0;   // s
  double contact_dampratio = 1.0;   // 1
  int solver_iterations = 20;       // Newton iterations at most (1-3 are used in contact)
  double solver_tolerance = 1e-10;  // 1, relative cost improvement that stops the solver
  // MuJoCo 2.2 sizes its buffers once (njmax, nconmax; its dense njmax x njmax matrix makes
  // 4000 cost 400 MB). The most this cell can make: 4 plug boxes against 6 world geoms, up to 8
  // contacts per box pair, is 192 contacts of 3 rows each (condim 3, elliptic), plus the weld's 6.
  int max_constraints = 600;  // njmax
  int max_contacts = 200;     // nconmax
};

// Ground truth thresholds (never seen by a skill).
struct TruthConfig {
  double seated_depth_tolerance = 0.3e-3;  // m, seated within this of the full depth
  double seated_tilt_tolerance = 0.035;    // rad, and the plug's axis within this of the cavity's
};

struct WorldConfig {
  geometry::PartConfig part;
  geometry::DsubConfig dsub;           // read when part.kind is dsub
  geometry::RoundPegConfig round_peg;  // when round_peg
  geometry::RectPegConfig rect_peg;    // when rect_peg
  geometry::MjcfPartConfig mjcf;       // when mjcf
  ReceptacleConfig receptacle;
  PlugStartConfig start;
  SensorConfig sensor;
  GraspConfig grasp;
  ServoConfig servo;
  RobotKind robot = RobotKind::kCartesianServo;  // the top-level `robot:`
  ArmConfig arm;                                 // read when robot is puma560 or ur5e
  PhysicsConfig physics;
  TruthConfig truth;
  // The robot's safety envelope, enforced by the control cycle's supervisor (world file
  // section `supervisor:`; a robot's limits belong to the cell, not to a skill).
  SupervisorLimits supervisor;
  std::uint64_t seed = 1;  // seeds every random stream of the cell (today: the sensor's)
};

// Physics steps per control period (the period is a whole number of steps; see validate()).
int substeps(const PhysicsConfig& p) noexcept;
// Contact solref time constant actually used: contact_timeconst, or twice the step if 0.
double contact_timeconst(const PhysicsConfig& p) noexcept;

// The world file's sections, in file order, each with its field table (name, unit, range,
// default, meaning): what the world file reader reads and validate() checks.
const std::vector<config::Section<WorldConfig>>& world_sections();

// The rules between fields (connector.pin_engagement_length <= connector.engagement_depth,
// physics.timestep a whole fraction of physics.control_period, the supervisor's), each broken
// one named by the field it is reported at.
std::vector<config::FieldProblem> world_rule_problems(const WorldConfig& c);

// Checks every field against its table, then the rules; throws std::invalid_argument with the
// first problem ("grasp.slip_force = -1 N is out of range (0, inf) N").
void validate(const WorldConfig& c);

}  // namespace smp::sim

namespace smp {
template <>
struct ChoiceNames<geometry::PartKind> {
  static constexpr std::array<std::string_view, 4> names{"dsub", "round_peg", "rect_peg", "mjcf"};
};
template <>
struct ChoiceNames<geometry::DShell> {
  static constexpr std::array<std::string_view, 5> names{"E", "A", "B", "C", "D"};
};
template <>
struct ChoiceNames<sim::RobotKind> {
  static constexpr std::array<std::string_view, 3> names{"cartesian_servo", "puma560", "ur5e"};
};
template <>
struct ChoiceNames<sim::GraspKind> {
  static constexpr std::array<std::string_view, 2> names{"rigid", "compliant"};
};
}  // namespace smp
