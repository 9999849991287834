#include "smp/ur/ur_robot.h"

#include <fmt/format.h>
#include <ur_client_library/exceptions.h>
#include <ur_client_library/log.h>
#include <ur_client_library/rtde/data_package.h>
#include <ur_client_library/ur/ur_driver.h>

#include <chrono>
#include <cmath>

#include "smp/control/fifo_thread.h"
#include "smp/spatial/wrench_transport.h"
#include "smp/ur/ur_kinematics.h"

namespace smp::ur {
namespace {

// Copies an RTDE package into a sample; false if a variable is missing.
bool take(const urcl::rtde_interface::DataPackage& p, UrSample& s) {
  urcl::vector3d_t cog{};
  bool ok = p.getData("timestamp", s.timestamp) && p.getData("actual_q", s.actual_q) &&
            p.getData("actual_qd", s.actual_qd) &&
            p.getData("actual_TCP_pose", s.actual_tcp_pose) &&
            p.getData("actual_TCP_speed", s.actual_tcp_speed) &&
            p.getData("target_TCP_speed", s.target_tcp_speed) &&
            p.getData("actual_TCP_force", s.actual_tcp_force) &&
            p.getData("ft_raw_wrench", s.ft_raw_wrench) && p.getData("tcp_offset", s.tcp_offset) &&
            p.getData("payload", s.payload) && p.getData("payload_cog", cog) &&
            p.getData("speed_scaling", s.speed_scaling) && p.getData("robot_mode", s.robot_mode) &&
            p.getData("safety_mode", s.safety_mode) && p.getData("runtime_state", s.runtime_state);
  s.payload_cog = cog;
  return ok;
}

}  // namespace

void quiet_client_library() noexcept { urcl::setLogLevel(urcl::LogLevel::WARN); }

UrRobot::UrRobot(const UrRobotConfig& config)
    : config_(config),
      task_T_base_(config.base_T_task().inverse()),
      flange_T_tcp_(config.flange_T_tcp()),
      kinematics_(nominal_kinematics(config.model)),
      limiter_(config.limits),
      halt_limiter_(config.limits) {
  const UrJointLimits j = joint_limits(config.model);
  joint_limits_.count = 6;
  joint_limits_.q_min = j.q_min;
  joint_limits_.q_max = j.q_max;
  joint_limits_.qd_max = j.qd_max;
  // The cell's own sensor first: a sensor that does not answer is refused before the arm is.
  if (config.link.wrench_source == WrenchSource::kNetFt) {
    sensor_T_tcp_ = config.netft.flange_T_sensor().inverse() * flange_T_tcp_;
    try {
      netft_ = std::make_unique<NetFtReceiver>(config.netft);
    } catch (const NetFtError& e) {
      throw UrConnectError(e.what());
    }
  }

  urcl::UrDriverConfiguration c;
  c.robot_ip = config.connection.host;
  c.script_file = SMP_UR_SCRIPT_FILE;  // the library's external_control.urscript (CMake)
  c.output_recipe = output_recipe();
  c.input_recipe = input_recipe();
  c.headless_mode = true;
  c.reverse_port = static_cast<std::uint32_t>(config.connection.reverse_port);
  c.script_sender_port = static_cast<std::uint32_t>(config.connection.script_sender_port);
  c.trajectory_port = static_cast<std::uint32_t>(config.connection.trajectory_port);
  c.script_command_port = static_cast<std::uint32_t>(config.connection.script_command_port);
  c.socket_reconnect_attempts = 1;  // an unreachable host is an error now, not a retry loop
  c.socket_reconnection_timeout = std::chrono::milliseconds(500);
  c.rtde_initialization_attempts = 1;
  c.handle_program_state = [this](bool running) {
    program_running_.store(running, std::memory_order_relaxed);
  };
  try {
    driver_ = std::make_unique<urcl::UrDriver>(c);
  } catch (const std::exception& e) {
    throw UrConnectError(fmt::format("the UR controller at {} did not answer as one: {}",
                                     config.connection.host, e.what()));
  }
  // The state, read here until the script has connected back and the arm runs.
  // The library's own thread reads RTDE (its blocking read would wait for ever on a controller
  // that goes silent with its socket open); ours takes each package, or times out in 100 ms.
  driver_->startRTDECommunication(true);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(config.connection.connect_timeout);
  auto package = std::make_unique<urcl::rtde_interface::DataPackage>(output_recipe());
  UrSample first;
  bool have_state = false;
  while (std::chrono::steady_clock::now() < deadline &&
         !(have_state && driver_->isReverseInterfaceConnected())) {
    if (driver_->getDataPackage(*package) && take(*package, first))
      have_state = true;
  }
  if (!have_state)
    throw UrConnectError(fmt::format("no RTDE state from {} within {} s", config.connection.host,
                                     config.connection.connect_timeout));
  if (!driver_->isReverseInterfaceConnected())
    throw UrConnectError(fmt::format(
        "the controller at {} did not run the script and connect back to port {} within {} s: "
        "is it in remote control, powered on with its brakes released, and can it reach this "
        "computer?",
        config.connection.host, config.connection.reverse_port, config.connection.connect_timeout));
  check_installation(first);
  latest_.publish(first);
  last_package_ns_.store(std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::steady_clock::now().time_since_epoch())
                             .count());
  state_thread_ = std::thread([this] { receive(); });
  state_thread_fifo_refused_ = run_at_fifo(state_thread_, kStateThreadPriority);
}

UrRobot::~UrRobot() {
  halt();
  // The state thread brings a moving command to zero; then it stops.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (!halt_done_.load() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  stop_.store(true);
  if (state_thread_.joinable()) state_thread_.join();
  if (driver_) {
    driver_->stopControl();
    driver_->stopPrimaryClientCommunication();
  }
}

void UrRobot::check_installation(const UrSample& s) const {
  const Pose installed = pose_from_ur(s.tcp_offset);
  const double tol = config_.tool.tcp_tolerance;
  const double dp = (installed.position - flange_T_tcp_.position).norm();
  const double da = installed.orientation.angularDistance(flange_T_tcp_.orientation);
  if (dp > tol || da > tol / 0.1) {
    throw UrConnectError(fmt::format(
        "the controller's TCP is p[{:.4f}, {:.4f}, {:.4f}, {:.4f}, {:.4f}, {:.4f}], {:.1f} mm and "
        "{:.2f} deg from the robot file's tool.tcp_position and tcp_rotation: install the same TCP "
        "on the controller, or correct the robot file",
        s.tcp_offset[0], s.tcp_offset[1], s.tcp_offset[2], s.tcp_offset[3], s.tcp_offset[4],
        s.tcp_offset[5], dp * 1e3, da * 180 / kPi));
  }
  if (std::abs(s.payload - config_.tool.payload_mass) > 0.05)
    throw UrConnectError(fmt::format(
        "the controller's payload is {:.3f} kg, the robot file's tool.payload_mass {:.3f} kg",
        s.payload, config_.tool.payload_mass));
  if (const RobotFault f = fault_of(s); f != RobotFault::kNone)
    throw UrConnectError(fmt::format("the arm is not ready to move: robot mode {}, safety mode {}",
                                     robot_mode_name(s.robot_mode),
                                     safety_mode_name(s.safety_mode)));
}

void UrRobot::receive() noexcept {
  auto package = std::make_unique<urcl::rtde_interface::DataPackage>(output_recipe());
  UrSample s;
  while (!stop_.load(std::memory_order_relaxed)) {
    bool got = false;
    try {
      got = driver_->getDataPackage(*package) && take(*package, s);  // waits up to 100 ms
    } catch (const std::exception&) {
      got = false;
    }
    if (!got) {  // 100 ms without the controller's state: stop the program while its socket is up
      link_fault_.store(RobotFault::kConnectionLost);
      halted_.store(true);
      stop_now();
      continue;  // latched; packages that come back are still published
    }
    s.received_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::steady_clock::now().time_since_epoch())
                        .count();
    latest_.publish(s);
    last_package_ns_.store(s.received_ns, std::memory_order_relaxed);
    packages_.fetch_add(1, std::memory_order_release);
    // The commands no longer reach the program, which still runs its last one: replace it by a
    // program of our own that stops the arm (the controller runs one program at a time).
    if (halted_.load(std::memory_order_acquire) && !stop_program_sent_ &&
        link_fault_.load(std::memory_order_relaxed) == RobotFault::kCommandLinkLost &&
        program_running_.load(std::memory_order_relaxed)) {
      stop_program_sent_ = true;
      try {
        driver_->sendScript("def smp_stop():\n  stopl(2.0)\nend\n");
      } catch (...) {
        // the primary interface is gone too: nothing more this driver can do
      }
    }
    if (halted_.load(std::memory_order_acquire) && !halt_done_.load(std::memory_order_relaxed)) {
      // Ramp the last command to zero, one controller period at a time, then stop the script.
      int expected = 0;
      if (!writer_.compare_exchange_strong(expected, 1)) continue;  // write() is mid-send
      const Twist& v = halt_limiter_.next_halting(kPeriod);
      const Vector6 xd = base_speed_from_tool_twist(pose_from_ur(s.actual_tcp_pose), v);
      const auto timeout = urcl::RobotReceiveTimeout::millisec(
          static_cast<unsigned>(std::lround(config_.link.command_timeout * 1e3)));
      if (!halt_limiter_.stopped()) {
        driver_->writeJointCommand(xd, urcl::comm::ControlMode::MODE_SPEEDL, timeout);
      } else {
        driver_->writeJointCommand(urcl::vector6d_t{}, urcl::comm::ControlMode::MODE_STOPPED,
                                   timeout);
        halt_done_.store(true);
      }
      writer_.store(0);
    }
  }
}

void UrRobot::read(RobotState& state) noexcept {
  latest_.read(sample_);
  const UrSample& s = sample_;
  if (s.timestamp != last_timestamp_) {  // a repeated controller time is not a new sample
    last_timestamp_ = s.timestamp;
    ++seq_;
    same_timestamp_ = 0;
  } else {
    ++same_timestamp_;
    ++repeated_;
  }
  const Pose base_T_tcp = pose_from_ur(s.actual_tcp_pose);
  state.t = s.timestamp;
  state.task_T_tool = task_T_base_ * base_T_tcp;
  state.twist = tool_twist_from_base_speed(base_T_tcp, s.actual_tcp_speed);
  state.wrench.stamp = s.timestamp;
  state.wrench.seq = seq_;
  switch (config_.link.wrench_source) {
    case WrenchSource::kFtRawWrench:
      state.wrench.wrench = tool_wrench_from_raw(flange_T_tcp_, s.ft_raw_wrench);
      break;
    case WrenchSource::kActualTcpForce:
      state.wrench.wrench = tool_wrench_from_tcp_force(base_T_tcp, s.actual_tcp_force);
      break;
    case WrenchSource::kNetFt:  // the sensor's own counter: a lost or repeated record shows
      netft_->latest(netft_sample_);
      state.wrench.wrench = transport_wrench(sensor_T_tcp_, netft_sample_.wrench);
      state.wrench.seq = netft_sample_.records;
      break;
  }
  state.joints = joint_limits_;
  for (std::size_t i = 0; i < 6; ++i) {
    state.joints.q[i] = s.actual_q[i];
    state.joints.qd[i] = s.actual_qd[i];
  }
  JointVec q;
  for (int i = 0; i < 6; ++i) q[i] = s.actual_q[static_cast<std::size_t>(i)];
  state.joints.manipulability = std::abs(kinematics_.jacobian_base(q, flange_T_tcp_).determinant());
  // The controller's own word first (an emergency stop also ends the program: its reason is
  // named, not the program's end), then the links.
  RobotFault fault = fault_of(s);
  const RobotFault link = link_fault_.load(std::memory_order_relaxed);
  if (fault == RobotFault::kNone && link == RobotFault::kConnectionLost) fault = link;
  if (fault == RobotFault::kNone && same_timestamp_ >= config_.link.stale_cycles)
    fault = RobotFault::kStaleState;
  // The program's end counts after a few cycles, so that a state sent in the same controller
  // cycle as the socket's close can name why (the program sends nothing meanwhile: it is gone).
  const bool program_gone = link == RobotFault::kCommandLinkLost ||
                            !program_running_.load(std::memory_order_relaxed);
  program_gone_cycles_ = program_gone ? program_gone_cycles_ + 1 : 0;
  // A new state while the program runs and nothing else is wrong: does the controller follow?
  if (same_timestamp_ == 0 && fault == RobotFault::kNone && !program_gone &&
      !halted_.load(std::memory_order_relaxed) && !echo_.check(s.target_tcp_speed, s.speed_scaling) &&
      echo_.unfollowed() >= kUnfollowedLimit)
    link_fault_.store(RobotFault::kCommandLinkLost);  // its program stopped reading the commands
  if (fault == RobotFault::kNone && program_gone_cycles_ > kProgramEndGraceCycles)
    fault = RobotFault::kCommandLinkLost;
  state.fault = fault;
}

void UrRobot::write(const Twist& v_ref_tool) noexcept {
  if (halted_.load(std::memory_order_acquire)) return;
  const Twist& v = limiter_.next(v_ref_tool, kPeriod);
  if (!send(v)) link_fault_.store(RobotFault::kCommandLinkLost);
}

bool UrRobot::send(const Twist& v_tool) noexcept {
  int expected = 0;
  if (!writer_.compare_exchange_strong(expected, 1)) return true;  // the halt ramp has it
  if (halted_.load(std::memory_order_acquire)) {
    writer_.store(0);
    return true;
  }
  const Vector6 xd = base_speed_from_tool_twist(pose_from_ur(sample_.actual_tcp_pose), v_tool);
  const auto timeout = urcl::RobotReceiveTimeout::millisec(
      static_cast<unsigned>(std::lround(config_.link.command_timeout * 1e3)));
  bool ok = false;
  try {
    ok = driver_->writeJointCommand(xd, urcl::comm::ControlMode::MODE_SPEEDL, timeout);
  } catch (...) {
    ok = false;
  }
  echo_.sent(xd);
  // The halt ramp starts from what was last sent.
  halt_limiter_ = limiter_;
  if (sample_.received_ns > 0) {
    const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::steady_clock::now().time_since_epoch())
                                 .count();
    latency_.add(static_cast<double>(now - sample_.received_ns) * 1e-9);
  }
  writer_.store(0);
  return ok;
}

void UrRobot::halt() noexcept {
  halted_.store(true, std::memory_order_release);
  // No state to ramp the command down by: stop the program now.
  const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::steady_clock::now().time_since_epoch())
                               .count();
  const auto stale_after = static_cast<std::int64_t>(3 * kPeriod * 1e9);
  if (link_fault_.load() != RobotFault::kNone ||
      now - last_package_ns_.load(std::memory_order_relaxed) > stale_after)
    stop_now();
}

void UrRobot::stop_now() noexcept {
  if (halt_done_.load()) return;
  // The reverse socket has one writer at a time: wait out a send under way (microseconds).
  bool mine = false;
  for (int i = 0; i < 100000 && !mine; ++i) {
    int expected = 0;
    mine = writer_.compare_exchange_strong(expected, 1);
    if (!mine) std::this_thread::yield();
  }
  if (!mine) return;  // never free: the state thread's ramp will send the stop
  if (!halt_done_.exchange(true)) {
    try {
      driver_->writeJointCommand(urcl::vector6d_t{}, urcl::comm::ControlMode::MODE_STOPPED,
                                 urcl::RobotReceiveTimeout::millisec(static_cast<unsigned>(
                                     std::lround(config_.link.command_timeout * 1e3))));
    } catch (...) {
      // the socket is gone too: the controller's read timeout stops the arm
    }
  }
  writer_.store(0);
}

}  // namespace smp::ur
