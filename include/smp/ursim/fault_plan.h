#pragma once
// Faults the emulator injects, each at a time after the driver's program starts to play (the
// controller's clock): what a real cell does to a driver when the network, the controller or
// the safety system acts. `smp ursim --fault KIND@SECONDS` (docs/ursim.md):
//  - emergency_stop: the safety system's ROBOT_EMERGENCY_STOP: the arm stops at once and is
//    powered off, the program stops; latched for the emulator's life (no button to release).
//  - protective_stop: a PROTECTIVE_STOP (as the force limit raises), latched until unlocked.
//  - rtde_stop: the RTDE server sends no more data packages; its sockets stay open.
//  - rtde_close: the RTDE server closes every client's socket.
//  - reverse_close: the program ends, closing its reverse socket (as a controller whose program
//    is stopped does).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace smp::ursim {

enum class InjectedFaultKind { kEmergencyStop, kProtectiveStop, kRtdeStop, kRtdeClose, kReverseClose };
std::string_view injected_fault_name(InjectedFaultKind kind) noexcept;  // "emergency_stop", ...

struct InjectedFault {
  InjectedFaultKind kind = InjectedFaultKind::kEmergencyStop;
  double at = 0.0;  // s after the program began to play, >= 0
};

// "KIND@SECONDS" (e.g. "rtde_stop@1.2"); nothing, and *why, for anything else.
std::optional<InjectedFault> parse_injected_fault(std::string_view text, std::string* why);

// What the emulator saw of an injected fault, on its own clock (s, controller time).
struct FaultRecord {
  InjectedFault fault;
  double injected_at = -1;      // s, when it was injected (-1: the program never got there)
  double last_commanded = -1;   // s, the last cycle after it in which the program commanded motion
  double last_moving = -1;      // s, the last cycle after it in which the TCP moved (> 1 mm/s)
};

}  // namespace smp::ursim
