// UR's own UrDriver (headless) commands the emulated UR5e in the script's joint modes, over its
// reverse interface, and reads the arm back over RTDE: SPEEDJ turns the wrist at the commanded
// speed (speedj's 40 rad/s^2 ramp), IDLE brings it to rest (stopj's 4 rad/s^2), SERVOJ follows a
// target ramp about a lookahead time behind and settles on a held target, STOPPED ends the
// program. An address and ports of their own, under the emulator tests' lock.
#include <gtest/gtest.h>
#include <ur_client_library/ur/ur_driver.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "ur/emulated_ur5e.h"
#include "smp/ur/ur_robot.h"

namespace smp::ur {
namespace {

using namespace std::chrono_literals;

struct DriverOnTheEmulator {
  DriverOnTheEmulator() : ur5e("127.0.0.26") {
    quiet_client_library();
    urcl::UrDriverConfiguration c;
    c.robot_ip = "127.0.0.26";
    c.script_file = SMP_UR_SCRIPT_FILE;
    c.output_recipe = {"timestamp", "actual_q", "actual_qd", "robot_mode", "safety_mode",
                       "runtime_state"};
    c.input_recipe = {"speed_slider_mask"};
    c.headless_mode = true;
    c.reverse_port = 50321;
    c.script_sender_port = 50322;
    c.trajectory_port = 50323;
    c.script_command_port = 50324;
    c.handle_program_state = [this](bool on) { program.store(on); };
    driver = std::make_unique<urcl::UrDriver>(c);
    driver->startRTDECommunication(false);
    package = std::make_unique<urcl::rtde_interface::DataPackage>(driver->getRTDEOutputRecipe());
  }
  bool wait_program(bool on) {
    for (int i = 0; i < 300 && program.load() != on; ++i) std::this_thread::sleep_for(10ms);
    return program.load() == on;
  }
  // One controller cycle: the next RTDE package, then `command` in `mode` (keepalive 200 ms).
  bool cycle(const urcl::vector6d_t& command, urcl::comm::ControlMode mode) {
    if (!driver->getDataPackageBlocking(package) || !package || !package->getData("actual_q", q) || !package->getData("actual_qd", qd))
      return false;
    return driver->writeJointCommand(command, mode, urcl::RobotReceiveTimeout::millisec(200));
  }

  test::EmulatedUr5e ur5e;
  std::atomic<bool> program{false};
  std::unique_ptr<urcl::UrDriver> driver;
  std::unique_ptr<urcl::rtde_interface::DataPackage> package;
  urcl::vector6d_t q{}, qd{};  // rad, rad/s: the last package's
};

TEST(JointModesOnTheEmulator, SpeedjTurnsTheWristAndIdleStopsIt) {
  DriverOnTheEmulator ur;
  ASSERT_TRUE(ur.wait_program(true)) << "the driver's program did not connect back";
  const urcl::vector6d_t speed{0, 0, 0, 0, 0, 0.2};  // rad/s, joint 6 (the wrist's last)
  for (int k = 0; k < 250; ++k) ASSERT_TRUE(ur.cycle(speed, urcl::comm::ControlMode::MODE_SPEEDJ));
  EXPECT_NEAR(ur.qd[5], 0.2, 0.02);  // rad/s, after 0.5 s (the ramp takes 5 ms)
  for (int j = 0; j < 5; ++j) EXPECT_LT(std::abs(ur.qd[static_cast<std::size_t>(j)]), 0.02) << j;
  // IDLE: 0.2 rad/s at 4 rad/s^2 is 50 ms to rest; with the cell's servo lag, well inside 0.2 s.
  const urcl::vector6d_t none{};
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(ur.cycle(none, urcl::comm::ControlMode::MODE_IDLE));
  EXPECT_LT(std::abs(ur.qd[5]), 0.005);
  ur.driver->stopControl();  // MODE_STOPPED: the script ends
  EXPECT_TRUE(ur.wait_program(false));
}

TEST(JointModesOnTheEmulator, ServojFollowsATargetAndSettlesOnIt) {
  DriverOnTheEmulator ur;
  ASSERT_TRUE(ur.wait_program(true)) << "the driver's program did not connect back";
  ASSERT_TRUE(ur.cycle(urcl::vector6d_t{}, urcl::comm::ControlMode::MODE_IDLE));
  const urcl::vector6d_t start = ur.q;
  urcl::vector6d_t target = start;
  const double v = 0.15;  // rad/s, joint 6's target ramp, for 0.4 s
  for (int k = 1; k <= 200; ++k) {
    target[5] = start[5] - v * 0.002 * k;
    ASSERT_TRUE(ur.cycle(target, urcl::comm::ControlMode::MODE_SERVOJ));
  }
  // Behind the ramp by about the lookahead time (0.03 s: 4.5 mrad), plus the cell's servo lag
  // and the time the target takes over the sockets: under 0.1 s (15 mrad), and not ahead.
  const double lag = ur.q[5] - target[5];  // rad
  EXPECT_GT(lag, 0.0);
  EXPECT_LT(lag, v * 0.1);
  EXPECT_NEAR(ur.qd[5], -v, 0.3 * v);
  // The target held for 0.4 s: the arm settles on it, the other joints where they were.
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(ur.cycle(target, urcl::comm::ControlMode::MODE_SERVOJ));
  EXPECT_NEAR(ur.q[5], target[5], 1e-3);
  for (int j = 0; j < 5; ++j)
    EXPECT_NEAR(ur.q[static_cast<std::size_t>(j)], start[static_cast<std::size_t>(j)], 2e-3) << j;
  ur.driver->stopControl();
  EXPECT_TRUE(ur.wait_program(false));
}

}  // namespace
}  // namespace smp::ur
