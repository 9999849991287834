// read(), write() and advance() allocate nothing after construction, in contact, with every
// sensor error and the controller's latency on, for every robot.
#include <gtest/gtest.h>

#include "cell_support.h"
#include "support/alloc_counter.h"

namespace smp::sim {
namespace {

class CellAllocation : public ::testing::TestWithParam<RobotKind> {};

TEST_P(CellAllocation, ControlCycleAllocatesNothing) {
  WorldConfig c;
  c.robot = GetParam();
  if (c.robot == RobotKind::kUr5e) c.arm = ArmConfig::ur5e();
  c.start.position = Vec3(0.0003, 0.0001, 0.001);  // slightly off the axis: wall contacts
  c.sensor = SensorConfig::lord_15_50_class();
  c.sensor.drift_rate << 1e-3, 0, 0, 0, 0, 1e-5;
  c.servo.dead_time = 0.004;  // s: the written references in flight through the delay's ring
  Cell cell(c);
  RobotState s;
  std::size_t allocations = 0;
  {
    smp::test::AllocationScope scope;
    for (int k = 0; k < 1500; ++k) {
      cell.read(s);
      cell.write(Twist(Vec3(0.0, 0.0, k < 1200 ? -0.005 : 0.0), Vec3(0.0, 0.0, 0.01)));
      cell.advance(1e-3);
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(cell.contacts(), 0);  // the loop did reach contact
  EXPECT_EQ(cell.mujoco_warnings(), 0);
  EXPECT_GT(s.wrench.seq, 700u);
}

INSTANTIATE_TEST_SUITE_P(Robots, CellAllocation,
                         ::testing::Values(RobotKind::kCartesianServo, RobotKind::kPuma560,
                                           RobotKind::kUr5e),
                         [](const auto& info) {
                           return std::string(
                               ChoiceNames<RobotKind>::names[static_cast<int>(info.param)]);
                         });

}  // namespace
}  // namespace smp::sim
