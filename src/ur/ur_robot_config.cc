#include "smp/ur/ur_robot_config.h"

#include "smp/ur/ur_frames.h"

namespace smp::ur {
namespace {

using Q = Quantity;
constexpr Range kPort = Range::closed(1, 65535);

constexpr double deg(double d) { return d * kPi / 180.0; }

}  // namespace

Pose UrRobotConfig::flange_T_tcp() const {
  return Pose(tool.tcp_position, quat_from_rotation_vector(tool.tcp_rotation));
}

Pose UrNetFt::flange_T_sensor() const {
  return Pose(position, quat_from_rotation_vector(rotation));
}

Pose UrRobotConfig::base_T_task() const {
  return Pose(task.position, quat_from_rotation_vector(task.rotation));
}

// The e-series datasheets (UR3e, UR5e, UR10e, UR16e): every joint's working range is +-360 deg;
// the joint speeds at most: UR3e base, shoulder, elbow 180 deg/s and wrists 360 deg/s; UR5e all
// 180 deg/s; UR10e and UR16e base and shoulder 120 deg/s, elbow and wrists 180 deg/s.
UrJointLimits joint_limits(UrModel model) {
  UrJointLimits l;
  l.q_min.fill(deg(-360));
  l.q_max.fill(deg(360));
  switch (model) {
    case UrModel::kUr3e:
      l.qd_max = {deg(180), deg(180), deg(180), deg(360), deg(360), deg(360)};
      break;
    case UrModel::kUr5e: l.qd_max.fill(deg(180)); break;
    case UrModel::kUr10e:
    case UrModel::kUr16e:
      l.qd_max = {deg(120), deg(120), deg(180), deg(180), deg(180), deg(180)};
      break;
  }
  return l;
}

const std::array<ParamSpec<UrConnection>, 6>& connection_fields() {
  using P = UrConnection;
  static const std::array<ParamSpec<P>, 6> t{
      text("host", &P::host, "the controller's IP address or host name", true),
      integer("reverse_port", &P::reverse_port, kPort,
              "the driver's: the script connects back here for the commands"),
      integer("script_sender_port", &P::script_sender_port, kPort,
              "the driver's: the script's text"),
      integer("trajectory_port", &P::trajectory_port, kPort, "the driver's: trajectory points"),
      integer("script_command_port", &P::script_command_port, kPort,
              "the driver's: script commands"),
      real("connect_timeout", &P::connect_timeout, Q::kTime, Range::open_closed(0, 600),
           "for the controller to run the script and connect back"),
  };
  return t;
}

const std::array<ParamSpec<UrTool>, 5>& tool_fields() {
  using P = UrTool;
  static const std::array<ParamSpec<P>, 5> t{
      vector3("tcp_position", &P::tcp_position, Q::kLength, Range::closed(0, 1),
              "the TCP (smp's tool point) in the flange frame, as installed on the controller"),
      vector3("tcp_rotation", &P::tcp_rotation, Q::kAngle, Range::closed(0, kPi),
              "the TCP's axes in the flange's: a rotation vector, as the controller writes it"),
      real("payload_mass", &P::payload_mass, Q::kMass, Range::closed(0, 35),
           "the payload as installed (gripper and part)"),
      vector3("payload_cog", &P::payload_cog, Q::kLength, Range::closed(0, 1),
              "the payload's centre of mass, flange frame"),
      real("tcp_tolerance", &P::tcp_tolerance, Q::kLength, Range::open_closed(0, 0.01),
           "how far the controller's TCP may be from tcp_position (and its rotation from "
           "tcp_rotation, tcp_tolerance / 0.1 m rad) before the driver refuses to start"),
  };
  return t;
}

const std::array<ParamSpec<UrTask>, 2>& task_fields() {
  using P = UrTask;
  static const std::array<ParamSpec<P>, 2> t{
      vector3("position", &P::position, Q::kLength, Range::closed(0, 3),
              "the task frame's origin (the fixture) in the robot's base frame"),
      vector3("rotation", &P::rotation, Q::kAngle, Range::closed(0, kPi),
              "the task frame's axes in the base's: a rotation vector (z up for a table fixture)"),
  };
  return t;
}

const std::array<ParamSpec<UrMotionLimits>, 6>& motion_limit_fields() {
  using P = UrMotionLimits;
  static const std::array<ParamSpec<P>, 6> t{
      real("max_speed", &P::max_speed, Q::kVelocity, Range::open_closed(0, 1),
           "the TCP's commanded speed at most (the skill's command is scaled down to it)"),
      real("max_angular_speed", &P::max_angular_speed, Q::kAngularVelocity,
           Range::open_closed(0, 3), "the TCP's commanded angular speed at most"),
      real("max_acceleration", &P::max_acceleration, Q::kAcceleration, Range::open_closed(0, 10),
           "how fast the command may change, linear"),
      real("max_angular_acceleration", &P::max_angular_acceleration, Q::kAngularAcceleration,
           Range::open_closed(0, 40), "how fast the command may change, angular"),
      real("halt_deceleration", &P::halt_deceleration, Q::kAcceleration, Range::open_closed(0, 10),
           "a halt ramps the TCP's speed to zero with this"),
      real("halt_angular_deceleration", &P::halt_angular_deceleration, Q::kAngularAcceleration,
           Range::open_closed(0, 40), "a halt ramps the angular speed to zero with this"),
  };
  return t;
}

const std::array<ParamSpec<UrLink>, 3>& link_fields() {
  using P = UrLink;
  static const std::array<ParamSpec<P>, 3> t{
      choice<&P::wrench_source>("wrench_source",
                                "ft_raw_wrench (the sensor's raw reading, flange frame), "
                                "actual_tcp_force (the controller's, payload taken out) or "
                                "netft (an ATI Net F/T of the cell's own: the netft: section)"),
      integer("stale_cycles", &P::stale_cycles, Range::closed(1, 500),
              "driver cycles (2 ms) without a new controller timestamp: a stale state, the run "
              "ends"),
      real("command_timeout", &P::command_timeout, Q::kTime, Range::closed(0.004, 0.2),
           "the script's read timeout: without a new command for this long the controller stops "
           "the arm"),
  };
  return t;
}

const std::array<ParamSpec<UrNetFt>, 7>& netft_fields() {
  using P = UrNetFt;
  static const std::array<ParamSpec<P>, 7> t{
      text("host", &P::host, "the Net F/T's IP address or host name"),
      integer("port", &P::port, kPort, "its RDT port (ATI's 49152)"),
      real("counts_per_force", &P::counts_per_force, Q::kDimensionless, Range::open_closed(0, 1e12),
           "counts per newton: the sensor's calibration (its web page's cfgcpf)"),
      real("counts_per_torque", &P::counts_per_torque, Q::kDimensionless, Range::open_closed(0, 1e12),
           "counts per newton metre (cfgcpt)"),
      vector3("position", &P::position, Q::kLength, Range::closed(0, 1),
              "the sensor's origin in the flange frame"),
      vector3("rotation", &P::rotation, Q::kAngle, Range::closed(0, kPi),
              "rotation vector of the sensor's axes in the flange's"),
      real("connect_timeout", &P::connect_timeout, Q::kTime, Range::open_closed(0, 60),
           "for the sensor's first record"),
  };
  return t;
}

}  // namespace smp::ur
