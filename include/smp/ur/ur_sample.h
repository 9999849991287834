#pragma once
// One RTDE data package of a UR controller as the driver keeps it: plain numbers, copied whole
// between threads (no strings, no allocation), and what its modes mean for a run.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "smp/robot/robot_io.h"
#include "smp/ur/ur_frames.h"

namespace smp::ur {

// The RTDE output variables the driver asks for, in this order (UR's RTDE guide).
const std::vector<std::string>& output_recipe();
// The inputs it claims: the speed slider, so that the run is not scaled down behind its back.
const std::vector<std::string>& input_recipe();

struct UrSample {
  double timestamp = 0.0;               // s, the controller's time since it started
  Vector6 actual_q{};                   // rad, joint positions
  Vector6 actual_qd{};                  // rad/s
  Vector6 actual_tcp_pose{};            // base_T_tcp as p[x, y, z, rx, ry, rz]
  Vector6 actual_tcp_speed{};           // m/s, rad/s, base axes
  Vector6 target_tcp_speed{};           // m/s, rad/s, base axes: what the controller commands
  Vector6 actual_tcp_force{};           // N, N m about the TCP, base axes, payload taken out
  Vector6 ft_raw_wrench{};              // N, N m about the flange origin, flange frame, raw
  Vector6 tcp_offset{};                 // flange_T_tcp as installed, p[...]
  double payload = 0.0;                 // kg, as installed
  std::array<double, 3> payload_cog{};  // m, flange frame
  double speed_scaling = 1.0;           // 1, the controller's scaling of every motion
  std::int32_t robot_mode = -1;         // UR's robot modes: 7 RUNNING
  std::int32_t safety_mode = 0;     // UR's safety modes: 1 NORMAL, 2 REDUCED, 3 PROTECTIVE_STOP ...
  std::uint32_t runtime_state = 0;  // 2 PLAYING
  std::int64_t received_ns = 0;     // ns, the driver's monotonic clock when the package arrived
};

// UR's robot and safety modes (RTDE guide; the client interface's values).
inline constexpr std::int32_t kRobotModeRunning = 7;
enum SafetyMode : std::int32_t {
  kSafetyNormal = 1,
  kSafetyReduced = 2,
  kSafetyProtectiveStop = 3,
  kSafetyRecovery = 4,
  kSafetySafeguardStop = 5,
  kSafetySystemEmergencyStop = 6,
  kSafetyRobotEmergencyStop = 7,
  kSafetyViolation = 8,
  kSafetyFault = 9,
  kSafetyValidateJointId = 10,
  kSafetyUndefined = 11,
  kSafetyAutomaticModeSafeguardStop = 12,
  kSafetyThreePositionEnablingStop = 13,
};

// What the sample's modes say for a run: kNone while the arm runs in normal or reduced mode; a
// protective or safeguard stop, an emergency stop, any other safety mode, or a robot mode other
// than RUNNING, each by its name.
RobotFault fault_of(const UrSample& s) noexcept;

std::string_view safety_mode_name(std::int32_t mode) noexcept;  // "PROTECTIVE_STOP", ...
std::string_view robot_mode_name(std::int32_t mode) noexcept;   // "RUNNING", ...

}  // namespace smp::ur
