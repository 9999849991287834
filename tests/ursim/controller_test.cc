// The controller's cycle and its power, brake and program state machine.
#include "smp/ursim/controller.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "smp/ursim/rtde_messages.h"
#include "smp/ursim/rtde_recipe.h"
#include "smp/ursim/sinusoid_source.h"
#include "support/alloc_counter.h"
#include "test_sources.h"

namespace smp::ursim {
namespace {

ControllerConfig quick() {
  ControllerConfig c;
  c.uptime = 100.0;
  c.power_on_time = 0.05;
  c.brake_release_time = 0.05;
  return c;
}

// Waits (up to 5 s) for the published robot mode.
bool reaches(Controller& c, RobotMode mode) {
  for (int i = 0; i < 500; ++i) {
    if (c.robot_mode() == mode) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(Controller, CyclesAreWholePeriodsFromTheUptime) {
  test::StillSource source;
  Controller c(source, quick());
  ControllerState s;
  std::uint64_t cycle = c.wait_cycle(0, 1.0, s);
  ASSERT_GT(cycle, 0u);
  for (int i = 0; i < 20; ++i) {
    const double before = s.timestamp;
    cycle = c.wait_cycle(cycle, 1.0, s);
    const double steps = (s.timestamp - before) / kControllerPeriod;
    EXPECT_GE(steps, 0.999);
    EXPECT_NEAR(steps, std::round(steps), 1e-6);  // a whole number of periods
  }
  EXPECT_GE(s.timestamp, 100.0);
}

// Paced by the wall clock: cycle n runs no earlier than n periods after the start, so the
// controller's time never runs ahead of the wall clock (an upper bound only: a busy machine
// may delay cycles, never advance them).
TEST(Controller, NeverAheadOfTheWallClock) {
  test::StillSource source;
  const auto start = std::chrono::steady_clock::now();
  Controller c(source, quick());
  ControllerState s;
  std::uint64_t cycle = 0;
  for (int i = 0; i < 100; ++i) {
    cycle = c.wait_cycle(cycle, 1.0, s);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_LE(s.timestamp - 100.0, wall + 1e-9) << "cycle " << cycle;
  }
  EXPECT_GE(cycle, 100u);
}

TEST(Controller, PowerOnThenBrakeRelease) {
  test::StillSource source;
  Controller c(source, quick());
  EXPECT_TRUE(reaches(c, RobotMode::kPowerOff));
  EXPECT_FALSE(c.brake_release());  // not powered
  EXPECT_TRUE(c.power_on());
  EXPECT_TRUE(reaches(c, RobotMode::kIdle));
  ControllerState s;
  c.latest(s);
  EXPECT_EQ(s.joint_mode[0], static_cast<std::int32_t>(JointMode::kIdle));
  EXPECT_EQ(s.robot_status_bits & 1u, 1u);  // power on
  EXPECT_TRUE(c.brake_release());
  EXPECT_TRUE(reaches(c, RobotMode::kRunning));
  c.latest(s);
  EXPECT_EQ(s.joint_mode[5], static_cast<std::int32_t>(JointMode::kRunning));
  EXPECT_TRUE(c.power_off());
  EXPECT_TRUE(reaches(c, RobotMode::kPowerOff));
}

TEST(Controller, ProgramNeedsARunningRobot) {
  test::StillSource source;
  Controller c(source, quick());
  EXPECT_FALSE(c.play());  // nothing loaded
  c.load_program("/programs/a.urp");
  EXPECT_FALSE(c.play());  // powered off
  c.power_on();
  c.brake_release();
  ASSERT_TRUE(reaches(c, RobotMode::kRunning));
  EXPECT_TRUE(c.play());
  EXPECT_TRUE(c.pause());
  EXPECT_EQ(c.program().state, RuntimeState::kPaused);
  EXPECT_TRUE(c.stop());
  EXPECT_FALSE(c.stop());
}

TEST(Controller, AProtectiveStopFromTheSourceLatchesUntilUnlocked) {
  test::StillSource source;
  Controller c(source, quick());
  source.protective_stop = true;
  for (int i = 0; i < 500 && c.safety_mode() != SafetyMode::kProtectiveStop; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(c.safety_mode(), SafetyMode::kProtectiveStop);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ControllerState s;
  c.latest(s);
  EXPECT_EQ(s.safety_mode, static_cast<std::int32_t>(SafetyMode::kProtectiveStop));
  EXPECT_EQ(s.safety_status_bits, 1u << 2);
  EXPECT_TRUE(c.unlock_protective_stop());
  EXPECT_EQ(c.safety_mode(), SafetyMode::kNormal);
}

TEST(Controller, AnEmergencyStopPowersOffAndHoldsThePowerOff) {
  test::StillSource source;
  Controller c(source, quick());
  c.load_program("prog");
  c.power_on();
  c.brake_release();
  ASSERT_TRUE(reaches(c, RobotMode::kRunning));
  ASSERT_TRUE(c.play());
  c.emergency_stop();
  EXPECT_EQ(c.safety_mode(), SafetyMode::kRobotEmergencyStop);
  EXPECT_EQ(c.program().state, RuntimeState::kStopped);
  ASSERT_TRUE(reaches(c, RobotMode::kPowerOff));
  ControllerState s;
  c.latest(s);
  EXPECT_EQ(s.safety_mode, static_cast<std::int32_t>(SafetyMode::kRobotEmergencyStop));
  EXPECT_EQ(s.safety_status_bits, 1u << 6 | 1u << 7);
  // Latched: no power, no program, and unlocking a protective stop does not clear it.
  EXPECT_FALSE(c.power_on());
  EXPECT_FALSE(c.play());
  EXPECT_FALSE(c.unlock_protective_stop());
  EXPECT_EQ(c.safety_mode(), SafetyMode::kRobotEmergencyStop);
}

// What the RTDE sender does per package (wait for the next cycle, copy its state, write the
// package) and what the cycle calls (the source), without a heap allocation.
TEST(Controller, ThePerPackagePathDoesNotAllocate) {
  SinusoidSource source;
  Controller c(source, quick());
  const auto recipe = rtde::make_output_recipe(
      "timestamp,actual_q,actual_qd,actual_TCP_pose,actual_TCP_speed,actual_TCP_force,"
      "ft_raw_wrench,robot_mode,safety_mode,runtime_state,joint_mode,input_int_register_3",
      500.0, 1);
  std::vector<std::uint8_t> buffer(rtde::kMaxPackageSize);
  ControllerState state;
  ControllerInputs inputs;
  std::uint64_t cycle = c.latest(state);
  const smp::test::AllocationScope scope;
  std::size_t bytes = 0;
  for (int i = 0; i < 50; ++i) {
    cycle = c.wait_cycle(cycle, 1.0, state);
    bytes += rtde::write_data_package(buffer, recipe, state);
    source.sample(state.timestamp, inputs, state);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(bytes, 50 * recipe.package_size);
}

// Records the scheduling of the thread the controller samples it on.
class SchedulingSource final : public StateSource {
 public:
  void sample(double, const ControllerInputs&, ControllerState&) noexcept override {
    int policy = 0;
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
    policy_.store(policy);
    priority_.store(param.sched_priority);
    samples_.fetch_add(1);
  }
  std::atomic<int> policy_{-1}, priority_{-1};
  std::atomic<long> samples_{0};
};

TEST(Controller, TheCycleRunsAtTheFifoPriorityAskedForWhereGranted) {
  SchedulingSource source;
  ControllerConfig config = quick();
  config.fifo_priority = 90;
  Controller c(source, config);
  ControllerState s;
  ASSERT_GT(c.wait_cycle(c.wait_cycle(0, 1.0, s), 1.0, s), 0u);
  if (c.fifo_refused() != 0) GTEST_SKIP() << "SCHED_FIFO refused here: " << c.fifo_refused();
  EXPECT_EQ(source.policy_.load(), SCHED_FIFO);
  EXPECT_EQ(source.priority_.load(), 90);
}

TEST(Controller, TheCycleStaysAtNormalPriorityByDefault) {
  SchedulingSource source;
  Controller c(source, quick());
  ControllerState s;
  ASSERT_GT(c.wait_cycle(c.wait_cycle(0, 1.0, s), 1.0, s), 0u);
  EXPECT_EQ(c.fifo_refused(), 0);
  EXPECT_EQ(source.policy_.load(), SCHED_OTHER);
}

}  // namespace
}  // namespace smp::ursim
