// The cell's model and its robot side: what loads, what read() reports in free space.
#include <gtest/gtest.h>

#include "cell_support.h"
#include "smp/geometry/connector_geometry.h"

namespace smp::sim {
namespace {

TEST(CellModel, EveryShellAndGraspLoads) {
  for (geometry::DShell t : {geometry::DShell::kE, geometry::DShell::kA, geometry::DShell::kB,
                             geometry::DShell::kC, geometry::DShell::kD}) {
    for (GraspKind g : {GraspKind::kRigid, GraspKind::kCompliant}) {
      WorldConfig c;
      c.dsub.shell = t;
      c.grasp.kind = g;
      Cell cell(c);
      // A free flange (7 positions) and, compliant, 6 grasp joints.
      EXPECT_EQ(cell.qpos().size(), g == GraspKind::kCompliant ? 13u : 7u);
      EXPECT_EQ(cell.qvel().size(), g == GraspKind::kCompliant ? 12u : 6u);
      EXPECT_NE(make_mjcf(c, cell.layout()).find(geometry::connector_table(t).name),
                std::string::npos);
    }
  }
}

TEST(CellModel, StartsWhereTheConfigSaysWithItsError) {
  WorldConfig c;
  c.receptacle.x = 0.1;
  c.receptacle.y = -0.05;
  c.start.position = Vec3(0.001, 0.002, 0.01);
  c.start.position_error = Vec3(0.0005, 0.0, 0.0);
  c.start.rotation = Vec3(0.0, 0.0, 0.3);
  c.start.rotation_error = Vec3(0.02, 0.0, 0.0);
  Cell cell(c);
  RobotState s;
  cell.read(s);
  const double face = c.part.base_thickness + c.dsub.depth;
  EXPECT_LT((s.task_T_tool.position - Vec3(0.1015, -0.048, face + 0.01)).norm(), 1e-12);
  const Quat q =
      Quat(Eigen::AngleAxisd(0.02, Vec3::UnitX())) * Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  EXPECT_LT(s.task_T_tool.orientation.angularDistance(q), 1e-12);
  EXPECT_EQ(s.t, 0.0);
  EXPECT_EQ(s.wrench.seq, 1u);
  // The part, as grasped, has its tip at the tool point.
  EXPECT_LT((cell.part_pose().position - s.task_T_tool.position).norm(), 1e-12);
}

TEST(CellModel, AdvanceStepsAWholeNumberOfPhysicsSteps) {
  Cell cell(WorldConfig{});
  cell.advance(1e-3);
  EXPECT_EQ(cell.steps(), 4);
  cell.advance(2.6e-3);  // 10.4 steps: 10
  EXPECT_EQ(cell.steps(), 14);
  cell.advance(0.0);  // at least one
  EXPECT_EQ(cell.steps(), 15);
  EXPECT_DOUBLE_EQ(cell.time(), 15 * 0.25e-3);
}

// The reported twist is the motion of the reported pose: compare it with the pose's finite
// difference while the servo follows a screw motion in free space.
TEST(CellModel, TwistIsTheDerivativeOfThePose) {
  WorldConfig c;
  c.start.position = Vec3(0, 0, 0.05);
  Cell cell(c);
  const Twist commanded(Vec3(0.01, -0.02, 0.005), Vec3(0.1, 0.05, -0.2));
  RobotState prev, now, next;
  cell.read(prev);
  double worst_v = 0.0, worst_w = 0.0, tracking = 0.0;
  for (int k = 0; k < 1000; ++k) {
    cell.write(commanded);
    cell.advance(test::kCycle);
    if (k == 0) {
      cell.read(now);
      continue;
    }
    cell.read(next);
    if (k > 500) {  // past the start-up
      const Mat3 R = now.task_T_tool.rotation();
      const Vec3 v = R.transpose() * (next.task_T_tool.position - prev.task_T_tool.position) /
                     (2 * test::kCycle);
      const Eigen::AngleAxisd turn(prev.task_T_tool.orientation.conjugate() *
                                   next.task_T_tool.orientation);
      const Vec3 w = turn.angle() * turn.axis() / (2 * test::kCycle);
      worst_v = std::max(worst_v, (v - Vec3(now.twist.linear())).norm());
      worst_w = std::max(worst_w, (w - Vec3(now.twist.angular())).norm());
      tracking = std::max(tracking, (now.twist - commanded).vector.norm());
    }
    prev = now;
    now = next;
  }
  EXPECT_LT(worst_v, 1e-5);   // m/s: central difference of a smooth motion
  EXPECT_LT(worst_w, 1e-4);   // rad/s
  EXPECT_LT(tracking, 1e-3);  // the servo tracks the reference
}

}  // namespace
}  // namespace smp::sim
