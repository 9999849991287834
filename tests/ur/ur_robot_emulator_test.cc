// The driver against the emulated UR5e over UR's protocols on loopback (an address of its own,
// the driver on ports of its own, under the emulator tests' lock): the control cycle's read() and
// write() allocate nothing, the arm follows the command, and a halt brings it to rest at the robot
// file's deceleration, after which nothing the cycle writes moves it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "smp/ur/robot_file.h"
#include "smp/ur/ur_robot.h"
#include "ur/emulated_ur5e.h"
#include "support/alloc_counter.h"

namespace smp::ur {
namespace {

using namespace std::chrono_literals;

UrRobotConfig robot_file() {
  RobotLoad load = load_robot_file(SMP_SOURCE_DIR "/robots/ur5e_ursim.yaml");
  UrRobotConfig c = *load.robot;
  c.connection.host = "127.0.0.25";
  c.connection.reverse_port = 50311;
  c.connection.script_sender_port = 50312;
  c.connection.trajectory_port = 50313;
  c.connection.script_command_port = 50314;
  return c;
}

// One 2 ms cycle: read, write, then wait for the next release (a sleep allocates nothing).
void cycle(UrRobot& robot, RobotState& s, const Twist& v,
           std::chrono::steady_clock::time_point& release) {
  robot.read(s);
  robot.write(v);
  release += 2ms;
  std::this_thread::sleep_until(release);
}

TEST(UrRobotOnTheEmulator, TheCycleAllocatesNothingAndAHaltRampsToRest) {
  const test::EmulatedUr5e ur5e("127.0.0.25");
  UrRobot robot(robot_file());
  RobotState s;
  const Twist up(Vec3(0, 0, 0.01), Vec3::Zero());  // m/s, tool frame: 10 mm/s up, in free air
  auto release = std::chrono::steady_clock::now();
  for (int k = 0; k < 100; ++k) cycle(robot, s, up, release);  // under way
  {
    const smp::test::AllocationScope scope;
    for (int k = 0; k < 250; ++k) cycle(robot, s, up, release);
    EXPECT_EQ(scope.allocations(), 0u);
  }
  EXPECT_EQ(s.fault, RobotFault::kNone);
  EXPECT_NEAR(s.twist.linear().z(), 0.01, 0.002);  // the arm follows (m/s)
  EXPECT_LT(std::abs(s.twist.linear().x()) + std::abs(s.twist.linear().y()), 0.002);
  EXPECT_GT(s.joints.manipulability, 0.01);  // m^3, from the UR5e's kinematics

  // The halt: 10 mm/s at 1 m/s^2 is 10 ms of ramp; with the controller's and the cell's lag
  // the arm is at rest well within 200 ms. The cycle goes on writing: nothing moves it.
  robot.halt();
  const auto halted = std::chrono::steady_clock::now();
  double at_rest = -1;  // s after the halt
  while (std::chrono::steady_clock::now() - halted < 1s) {
    cycle(robot, s, up, release);
    if (at_rest < 0 && s.twist.linear().norm() < 0.0005)
      at_rest = std::chrono::duration<double>(std::chrono::steady_clock::now() - halted).count();
  }
  ASSERT_GE(at_rest, 0.0) << "still moving 1 s after the halt";
  EXPECT_LT(at_rest, 0.2);
  EXPECT_LT(s.twist.linear().norm(), 0.0005);
  // The script got STOPPED and ended: the driver says its command link is gone.
  EXPECT_EQ(s.fault, RobotFault::kCommandLinkLost);
}

}  // namespace
}  // namespace smp::ur
