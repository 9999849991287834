#pragma once
// What a robot file (docs/hardware-ur.md, "The robot file") says about one UR e-series arm: how
// to reach its controller, its TCP and payload as installed, where the task frame (the fixture)
// is in its base, the driver's motion limits and link checks, the F/T source, the supervisor's
// limits. SI units; frames as in ur/ur_frames.h.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "smp/config/fields.h"
#include "smp/control/supervisor.h"
#include "smp/spatial/pose.h"

namespace smp::ur {

enum class UrModel : std::uint8_t { kUr3e, kUr5e, kUr10e, kUr16e };
// Which RTDE output the tool wrench is read from (ur/ur_frames.h says each one's frame).
enum class WrenchSource : std::uint8_t {
  kFtRawWrench,     // ft_raw_wrench: the sensor's raw reading, the payload's weight in it
  kActualTcpForce,  // actual_TCP_force: the controller's, with the payload's weight taken out
  kNetFt,           // an ATI Net F/T (or Axia80) of the cell's own, over RDT (the netft: section)
};

// The controller's own ports are fixed (primary 30001, RTDE 30004, dashboard 29999: UR's client
// library connects to those); the driver's, which the script connects back to, are set here.
struct UrConnection {
  std::string host;                 // the controller's address (required)
  int reverse_port = 50001;         // the driver listens: the script connects back to it
  int script_sender_port = 50002;   // the driver listens
  int trajectory_port = 50003;      // the driver listens
  int script_command_port = 50004;  // the driver listens
  double connect_timeout = 10.0;    // s, for the controller to run the script and connect back
};

struct UrTool {
  Vec3 tcp_position = Vec3::Zero();  // m, the TCP in the flange frame (the installed TCP)
  Vec3 tcp_rotation = Vec3::Zero();  // rad, rotation vector of the TCP's axes in the flange's
  double payload_mass = 0.0;         // kg, as installed
  Vec3 payload_cog = Vec3::Zero();   // m, the payload's centre of mass, flange frame
  // How far the controller's installed TCP may be from this one before the driver refuses it.
  double tcp_tolerance = 0.0005;  // m; and tcp_tolerance / 0.1 m rad for its rotation
};

struct UrTask {
  Vec3 position = Vec3::Zero();  // m, the task frame's origin in the robot's base frame
  Vec3 rotation = Vec3::Zero();  // rad, rotation vector of the task frame's axes in the base's
};

struct UrMotionLimits {
  double max_speed = 0.1;          // m/s, the TCP's commanded speed at most
  double max_angular_speed = 0.5;  // rad/s
  // Between two commands: the cell's supervisor's 10 m/s^2 (a fast skill stops a 41 mm/s edge
  // move within a millimetre: 0.5 m/s^2 would coast 1.7 mm past it), and speedl's 40 rad/s^2.
  double max_acceleration = 10.0;          // m/s^2
  double max_angular_acceleration = 40.0;  // rad/s^2
  double halt_deceleration = 1.0;          // m/s^2, halt() ramps the TCP's speed down with this
  double halt_angular_deceleration = 4.0;  // rad/s^2
};

struct UrLink {
  WrenchSource wrench_source = WrenchSource::kFtRawWrench;
  // Cycles of the driver's 500 Hz stream without a new controller timestamp: a stale state.
  int stale_cycles = 10;
  // s, the script's read timeout: with no new command for this long the controller stops the
  // arm by itself (the reverse interface's keepalive).
  double command_timeout = 0.02;
};

// An ATI Net F/T or Axia80 at the flange, streaming over UDP (ur/netft_protocol.h).
struct UrNetFt {
  std::string host;                // the sensor's address (required for wrench_source: netft)
  int port = 49152;                // its RDT port
  double counts_per_force = 1e6;   // counts per N: the sensor's calibration (its cfgcpf)
  double counts_per_torque = 1e6;  // counts per N m (its cfgcpt)
  Vec3 position = Vec3::Zero();    // m, the sensor's origin in the flange frame
  Vec3 rotation = Vec3::Zero();    // rad, rotation vector of the sensor's axes in the flange's
  double connect_timeout = 2.0;    // s, for its first record
  Pose flange_T_sensor() const;
};

struct UrRobotConfig {
  std::string name;  // for reports
  UrModel model = UrModel::kUr5e;
  UrConnection connection;
  UrTool tool;
  UrTask task;
  UrMotionLimits limits;
  UrLink link;
  UrNetFt netft;  // read where link.wrench_source is netft
  SupervisorLimits supervisor;

  Pose flange_T_tcp() const;
  Pose base_T_task() const;
};

// The model's joint limits as its datasheet gives them: rad, rad/s (both ways).
struct UrJointLimits {
  std::array<double, 6> q_min{}, q_max{}, qd_max{};
};
UrJointLimits joint_limits(UrModel model);

const std::array<ParamSpec<UrConnection>, 6>& connection_fields();
const std::array<ParamSpec<UrTool>, 5>& tool_fields();
const std::array<ParamSpec<UrTask>, 2>& task_fields();
const std::array<ParamSpec<UrMotionLimits>, 6>& motion_limit_fields();
const std::array<ParamSpec<UrLink>, 3>& link_fields();
const std::array<ParamSpec<UrNetFt>, 7>& netft_fields();

}  // namespace smp::ur

namespace smp {
template <>
struct ChoiceNames<ur::UrModel> {
  static constexpr std::array<std::string_view, 4> names{"ur3e", "ur5e", "ur10e", "ur16e"};
};
template <>
struct ChoiceNames<ur::WrenchSource> {
  static constexpr std::array<std::string_view, 3> names{"ft_raw_wrench", "actual_tcp_force",
                                                         "netft"};
};
}  // namespace smp
