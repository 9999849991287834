#include "smp/ur/ur_sample.h"

#include <string>

namespace smp::ur {

const std::vector<std::string>& output_recipe() {
  static const std::vector<std::string> names{
      "timestamp",        "actual_q",      "actual_qd",   "actual_TCP_pose", "actual_TCP_speed",
      "actual_TCP_force", "ft_raw_wrench", "tcp_offset",  "payload",         "payload_cog",
      "speed_scaling",    "robot_mode",    "safety_mode", "runtime_state",   "target_TCP_speed"};
  return names;
}

const std::vector<std::string>& input_recipe() {
  static const std::vector<std::string> names{"speed_slider_mask", "speed_slider_fraction"};
  return names;
}

RobotFault fault_of(const UrSample& s) noexcept {
  switch (s.safety_mode) {
    case kSafetyNormal:
    case kSafetyReduced: break;
    case kSafetyProtectiveStop:
    case kSafetySafeguardStop:
    case kSafetyAutomaticModeSafeguardStop:
    case kSafetyThreePositionEnablingStop: return RobotFault::kProtectiveStop;
    case kSafetySystemEmergencyStop:
    case kSafetyRobotEmergencyStop: return RobotFault::kEmergencyStop;
    default: return RobotFault::kSafetyFault;
  }
  return s.robot_mode == kRobotModeRunning ? RobotFault::kNone : RobotFault::kNotRunning;
}

std::string_view safety_mode_name(std::int32_t mode) noexcept {
  static constexpr std::string_view names[] = {"UNKNOWN",
                                               "NORMAL",
                                               "REDUCED",
                                               "PROTECTIVE_STOP",
                                               "RECOVERY",
                                               "SAFEGUARD_STOP",
                                               "SYSTEM_EMERGENCY_STOP",
                                               "ROBOT_EMERGENCY_STOP",
                                               "VIOLATION",
                                               "FAULT",
                                               "VALIDATE_JOINT_ID",
                                               "UNDEFINED_SAFETY_MODE",
                                               "AUTOMATIC_MODE_SAFEGUARD_STOP",
                                               "SYSTEM_THREE_POSITION_ENABLING_STOP"};
  return mode >= 1 && mode <= 13 ? names[mode] : names[0];
}

std::string_view robot_mode_name(std::int32_t mode) noexcept {
  static constexpr std::string_view names[] = {
      "NO_CONTROLLER", "DISCONNECTED", "CONFIRM_SAFETY", "BOOTING", "POWER_OFF",
      "POWER_ON",      "IDLE",         "BACKDRIVE",      "RUNNING", "UPDATING_FIRMWARE"};
  return mode >= -1 && mode <= 8 ? names[mode + 1] : "UNKNOWN";
}

}  // namespace smp::ur
