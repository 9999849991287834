#pragma once
// Faults the emulator injects, each at a time after the driver's program starts to play (the
// controller's clock): what a real cell does to a driver when the network, the controller, the
// safety system or the sensor acts. `smp ursim --fault KIND@SECONDS[:VALUE]` (docs/ursim.md):
//  - emergency_stop: the safety system's ROBOT_EMERGENCY_STOP: the arm stops at once and is
//    powered off, the program stops; latched for the emulator's life (no button to release).
//  - protective_stop: a PROTECTIVE_STOP (as the force limit raises), latched until unlocked.
//  - rtde_stop: the RTDE server sends no more data packages; its sockets stay open.
//  - rtde_close: the RTDE server closes every client's socket.
//  - rtde_drop:S: no data packages for S seconds (default 0.05), then the stream goes on.
//  - rtde_repeat:S: for S seconds (default 0.05) every package repeats the state of the cycle
//    the fault came in (its timestamp too), as a controller whose state stopped updating.
//  - rtde_delay:S: from then on every package is S seconds late (default 0.005): a gap of S,
//    then the stream S behind the controller (at most 0.12 s).
//  - reverse_close: the program ends, closing its reverse socket (as a controller whose program
//    is stopped does).
//  - reverse_unread: the program stops reading its reverse socket (hung) and goes on with the
//    last command it read.
//  - ft_freeze: the F/T reading holds its last value from then on.
//  - ft_bias:N: a force step of N newtons (default 10) along the TCP's z, from then on.
//  - ft_saturate:N: each force component clipped at +-N newtons (default 5) from then on.
//  - joint_limit: the wrist's last joint (6) may not move on from where it is: past it the
//    controller raises a protective stop (its joint position limit).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace smp::ursim {

enum class InjectedFaultKind {
  kEmergencyStop,
  kProtectiveStop,
  kRtdeStop,
  kRtdeClose,
  kRtdeDrop,
  kRtdeRepeat,
  kRtdeDelay,
  kReverseClose,
  kReverseUnread,
  kFtFreeze,
  kFtBias,
  kFtSaturate,
  kJointLimit,
};
std::string_view injected_fault_name(InjectedFaultKind kind) noexcept;  // "emergency_stop", ...
const std::vector<InjectedFaultKind>& injected_fault_kinds();           // every kind, in order

struct InjectedFault {
  InjectedFaultKind kind = InjectedFaultKind::kEmergencyStop;
  double at = 0.0;     // s after the program began to play, >= 0
  double value = 0.0;  // the kind's size: s (rtde_drop, rtde_repeat, rtde_delay), N (ft_*)
};

// "KIND@SECONDS" or "KIND@SECONDS:VALUE" (e.g. "rtde_drop@1.2:0.03"); nothing, and *why, for
// anything else (a VALUE for a kind that takes none, one out of its range).
std::optional<InjectedFault> parse_injected_fault(std::string_view text, std::string* why);

// What the emulator saw of an injected fault, on its own clock (s, controller time).
struct FaultRecord {
  InjectedFault fault;
  double injected_at = -1;     // s, when it was injected (-1: the program never got there)
  double last_commanded = -1;  // s, the last cycle after it in which the program commanded motion
  double last_unbraked = -1;   // s, ... in which that command did not slow (a halt slows it)
  double last_moving = -1;     // s, the last cycle after it in which the TCP moved (> 1 mm/s)
};

}  // namespace smp::ursim
