#pragma once
// The emulated controller running UR's external_control.urscript (the script UR's client
// library sends in headless mode): what it connects back to, read from the script's text, and
// the loop it runs on its reverse socket, natively (the emulator interprets no URScript: it
// recognises this script by its sockets and runs its protocol, as the library's
// doc/architecture/reverse_interface.rst and the script itself define it):
//  - connects to the trajectory, script command and reverse sockets at the host and ports the
//    driver wrote into the script, in that order, each with up to 5 attempts 0.2 s apart;
//  - reads messages of 8 big-endian int32 from the reverse socket: [0] the read timeout for the
//    next read (ms), [1..6] the motion target times MULT_jointstate, [7] the control mode; the
//    first read blocks;
//  - a read that times out ends the program (the script's "Socket timed out waiting for command
//    on reverse_socket"): the arm stops (stopj at 4 rad/s^2); so does control mode STOPPED (-2);
//  - reads the script command socket's 28-int32 commands, the trajectory socket's points.
// What the modes do to the arm is ursim/script_motion.h's.
// The motion itself (speedl's ramp, joint limits) is the cell's, fed by command().
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace smp::ursim {

// What the script connects to and scales by, as the driver filled in its placeholders.
struct ExternalControlScript {
  std::string host;             // the driver's address
  int trajectory_port = 0;      // "trajectory_socket"
  int script_command_port = 0;  // "script_command_socket"
  int reverse_port = 0;         // "reverse_socket"
  double mult_jointstate = 0;   // MULT_jointstate: a target is int32 / this
  double servoj_lookahead_time = 0;  // s, servoj()'s lookahead_time, as the driver filled it in
};
// Reads them from the script's text; nothing (and *why) when it is not external_control.urscript
// as the driver fills it in.
std::optional<ExternalControlScript> read_external_control(const std::string& text,
                                                           std::string* why = nullptr);

// The script's control modes (its MODE_* constants).
enum class ControlMode : std::int32_t {
  kStopped = -2,
  kUninitialized = -1,
  kIdle = 0,
  kServoJ = 1,
  kSpeedJ = 2,
  kForward = 3,
  kSpeedL = 4,
  kPose = 5,
  kFreedrive = 6,
  kToolInContact = 7,
  kTorque = 8,
};
const char* control_mode_name(ControlMode mode) noexcept;  // "SPEEDL", ...

// The command the script holds: its mode and its target, as last received.
struct ScriptCommand {
  ControlMode mode = ControlMode::kUninitialized;
  std::array<double, 6> target{};  // SPEEDL: base frame m/s, rad/s; SPEEDJ: rad/s; SERVOJ: rad
  std::uint64_t messages = 0;      // reverse-socket messages received
  bool running = false;            // the script's loop runs (connected, not timed out or stopped)
};

// Why the program ended.
enum class ScriptEnd { kRunning, kConnectFailed, kReadTimeout, kStopped, kSocketClosed, kHalted };
const char* script_end_text(ScriptEnd end) noexcept;

class ExternalControl {
 public:
  using Log = std::function<void(const std::string&)>;  // textmsg()s and the emulator's notes

  // Starts the script's thread (at SCHED_FIFO `fifo_priority` where granted, 0 normal): it
  // connects back and runs the loop until it ends or stop().
  ExternalControl(ExternalControlScript script, Log log = {}, int fifo_priority = 0);
  ~ExternalControl();  // stop() and join
  ExternalControl(const ExternalControl&) = delete;
  ExternalControl& operator=(const ExternalControl&) = delete;

  // The command now (any thread; a short lock, no allocation).
  ScriptCommand command() const noexcept;
  ScriptEnd end() const noexcept { return end_.load(); }
  const ExternalControlScript& script() const noexcept { return script_; }
  // Ends the program from outside (the dashboard's stop, a protective stop): the sockets close.
  void stop() noexcept;
  // An injected fault: the script's loop stops reading the reverse socket (hung), and the arm
  // goes on with the command it holds; its read timeout cannot fire, as nothing reads.
  void stop_reading() noexcept { unread_.store(true); }

 private:
  void run() noexcept;
  bool loop(int reverse) noexcept;  // false when it ended

  ExternalControlScript script_;
  Log log_;
  mutable std::mutex mutex_;
  ScriptCommand command_;
  std::atomic<ScriptEnd> end_{ScriptEnd::kRunning};
  std::atomic<bool> stop_{false};
  std::atomic<bool> unread_{false};
  std::atomic<int> sockets_[3] = {-1, -1, -1};  // trajectory, script command, reverse
  std::thread thread_;
};

}  // namespace smp::ursim
