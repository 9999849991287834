#pragma once
// A Universal Robots e-series arm behind RobotIo and Haltable, on UR's client library
// (Universal_Robots_Client_Library): the state from RTDE at the controller's 500 Hz, the
// commands through the reverse interface in SPEEDL mode, the script sent by the driver
// (headless mode). docs/hardware-ur.md says how to commission it; ur/ur_frames.h gives the
// frames. The control cycle's calls (read, write) copy plain numbers and write one socket
// message: no allocation, lock, string or exception.
//
// Threads: the client library's RTDE thread receives every package; the driver's own state
// thread takes each (waiting at most 100 ms: longer is a lost connection), turns it into a
// UrSample and publishes it (ur/latest_value.h); read() takes the newest. After halt() the state thread
// ramps the command to zero at the halt deceleration, sends the stop, and nothing more is sent.
// With no state to ramp by (the RTDE link lost, or no package for three periods) the halt sends
// the stop at once: the controller's program then stops the arm as stopj(4.0).
#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "smp/robot/dh_arm.h"
#include "smp/robot/robot_io.h"
#include "smp/ur/command_echo.h"
#include "smp/ur/command_limiter.h"
#include "smp/ur/latency_histogram.h"
#include "smp/ur/latest_value.h"
#include "smp/ur/netft_receiver.h"
#include "smp/ur/ur_robot_config.h"
#include "smp/ur/ur_sample.h"

namespace urcl {
class UrDriver;
}

namespace smp::ur {

// Why the driver could not start; before anything moved.
class UrConnectError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// UR's client library logs to the console at INFO; from now on, warnings and errors only.
void quiet_client_library() noexcept;

class UrRobot final : public RobotIo, public Haltable {
 public:
  static constexpr double kPeriod = 0.002;  // s, the e-series controller's cycle (500 Hz)
  // SCHED_FIFO priority of the state thread, which takes each RTDE package from UR's library
  // (its reader at 99) and releases the cycle (RealtimeOptions::priority, 80): between the two.
  static constexpr int kStateThreadPriority = 85;

  // Connects to the controller: sends the script, waits for it to connect back, starts RTDE,
  // checks the installed TCP and payload against the robot file's and that the arm runs.
  // @throw UrConnectError naming what failed (the host, the port, the mismatch).
  explicit UrRobot(const UrRobotConfig& config);
  ~UrRobot() override;  // halts if moving, stops the script, disconnects
  UrRobot(const UrRobot&) = delete;
  UrRobot& operator=(const UrRobot&) = delete;

  void read(RobotState& state) noexcept override;
  void write(const Twist& v_ref_tool) noexcept override;
  void halt() noexcept override;

  // The sample the last read() used (the controller's modes for the trace).
  const UrSample& sample() const noexcept { return sample_; }
  const UrRobotConfig& config() const noexcept { return config_; }
  std::uint64_t packages() const noexcept { return packages_.load(std::memory_order_relaxed); }
  // The same count, bumped (release) after each package is published: what a PackageClock
  // (ur/package_clock.h) paces the cycle by.
  const std::atomic<std::uint64_t>& package_counter() const noexcept { return packages_; }
  // ns, steady clock: when the newest package arrived (stored before the count is bumped).
  const std::atomic<std::int64_t>& package_arrival_ns() const noexcept { return last_package_ns_; }
  // From a state's arrival (the driver's state thread) to the command sent on it (write()), for
  // every command; and the cycles whose state was not new (the controller's timestamp repeated).
  const LatencyHistogram& command_latency() const noexcept { return latency_; }
  std::uint64_t repeated_states() const noexcept { return repeated_; }
  // The Net F/T's receiver where link.wrench_source is netft (its counts), else null.
  const NetFtReceiver* netft() const noexcept { return netft_.get(); }
  // The error with which SCHED_FIFO was refused to the state thread (0: granted): then another
  // program's work on the same cores can delay a state past its cycle (a stale_state).
  int state_thread_fifo_refused() const noexcept { return state_thread_fifo_refused_; }

 private:
  void receive() noexcept;  // the state thread
  bool send(const Twist& v_tool) noexcept;
  void check_installation(const UrSample& s) const;  // @throw UrConnectError

  UrRobotConfig config_;
  Pose task_T_base_;
  Pose flange_T_tcp_;
  JointStatus joint_limits_;
  DhArm kinematics_;  // for |det J| at the measured joints
  std::unique_ptr<urcl::UrDriver> driver_;
  std::unique_ptr<NetFtReceiver> netft_;  // link.wrench_source: netft
  Pose sensor_T_tcp_;                     // the Net F/T's frame to the TCP's
  LatestValue<UrSample> latest_;
  std::thread state_thread_;
  int state_thread_fifo_refused_ = 0;

  void stop_now() noexcept;  // sends the stop (MODE_STOPPED) now, once

  // The cycle's thread.
  UrSample sample_;
  NetFtSample netft_sample_;
  double last_timestamp_ = -1.0;
  std::uint64_t seq_ = 0;
  int same_timestamp_ = 0;
  int program_gone_cycles_ = 0;                   // cycles since the program was seen gone
  CommandEcho echo_;                              // does the controller follow the commands?
  static constexpr int kUnfollowedLimit = 10;     // new states in a row that it does not: 20 ms
  static constexpr int kProgramEndGraceCycles = 3;  // 6 ms
  CommandLimiter limiter_;
  LatencyHistogram latency_;
  std::uint64_t repeated_ = 0;

  // Between threads.
  std::atomic<bool> stop_{false};
  std::atomic<bool> halted_{false};
  std::atomic<bool> halt_done_{false};
  std::atomic<int> writer_{0};  // 1 while a thread sends on the reverse socket
  std::atomic<RobotFault> link_fault_{RobotFault::kNone};
  std::atomic<bool> program_running_{false};
  bool stop_program_sent_ = false;  // the state thread's
  std::atomic<std::uint64_t> packages_{0};
  std::atomic<std::int64_t> last_package_ns_{0};  // ns, steady clock: the newest package's arrival
  CommandLimiter halt_limiter_;
};

}  // namespace smp::ur
