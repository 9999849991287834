// Cell::truth() and the trace's truth columns: the same numbers, bit for bit, as the cell's
// separate truth calls, through an insertion (seated at the end); and no allocation, since a
// run's observer calls them after every cycle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cell_support.h"
#include "smp/sim/truth_columns.h"
#include "support/alloc_counter.h"

namespace smp::sim {
namespace {

void expect_truth_of(const Cell& cell) {
  const CellTruth t = cell.truth();
  EXPECT_EQ(t.depth, cell.insertion_depth());
  EXPECT_EQ(t.seated, cell.seated());
  EXPECT_EQ(t.tilt, cell.tilt());
  const Pose& receptacle = cell.layout().task_T_receptacle;
  const Pose part = cell.part_pose();
  const Vec3 tip = receptacle.orientation.conjugate() * (part.position - receptacle.position);
  EXPECT_EQ(t.tip, tip);
  const Vec3 x_axis = receptacle.orientation.conjugate() * (part.orientation * Vec3::UnitX());
  EXPECT_EQ(t.yaw, std::atan2(x_axis.y(), x_axis.x()));
  // The orientation turns the receptacle's frame into the part's: its x axis is x_axis.
  EXPECT_LT((t.orientation * Vec3::UnitX() - x_axis).norm(), 1e-12);
  EXPECT_NEAR(std::acos(std::clamp((t.orientation * Vec3::UnitZ()).z(), -1.0, 1.0)), t.tilt, 1e-9);
}

TEST(CellTruth, IsTheCellsTruthCallsAtOnceAndAllocatesNothing) {
  WorldConfig c;
  c.start.position = Vec3(0, 0, 0.005);  // m, 5 mm above the mating face, on the cavity's axis
  Cell cell(c);
  // Down at 5 mm/s until the set point is 1 mm past the full depth, then hold (as
  // cell_insertion_test.cc).
  const double stop_z = test::face_z(cell) - c.dsub.depth - 1e-3;
  TruthColumns columns;
  const auto named = columns.columns();
  ASSERT_EQ(named.size(), 11u);
  EXPECT_EQ(named[0].first, "truth.depth");
  EXPECT_EQ(named[6].first, "truth.tilt");
  EXPECT_EQ(named[7].first, "truth.qw");
  EXPECT_EQ(named[10].first, "truth.qz");
  expect_truth_of(cell);
  std::size_t allocations = 0;
  bool was_seated = false;
  // Made before the scope: the std::function holding it allocates.
  const std::function<Twist(const RobotState&, bool&)> control = [&](const RobotState& s, bool&) {
    columns.update(cell);
    was_seated = was_seated || cell.truth().seated;
    const bool going = cell.servo().pose().position.z() > stop_z;
    return going ? test::task_velocity(s, Vec3(0, 0, -0.005)) : Twist::Zero();
  };
  {
    smp::test::AllocationScope scope;
    test::run(cell, 3.0, control);
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  expect_truth_of(cell);
  columns.update(cell);
  const CellTruth t = cell.truth();
  EXPECT_EQ(*named[0].second, t.depth);
  EXPECT_EQ(*named[1].second, t.seated ? 1.0 : 0.0);
  EXPECT_EQ(*named[2].second, t.tip.x());
  EXPECT_EQ(*named[4].second, t.tip.z());
  EXPECT_EQ(*named[5].second, t.yaw);
  EXPECT_EQ(*named[7].second, t.orientation.w());
  EXPECT_EQ(*named[10].second, t.orientation.z());
  EXPECT_TRUE(was_seated);
  EXPECT_TRUE(t.seated);
  EXPECT_GT(t.depth, 0.0);
}

}  // namespace
}  // namespace smp::sim

namespace smp::sim {
namespace {

// A fixture out of true (receptacle.tilt_x, tilt_y): the cavity's axis is the task z turned about
// task x, then task y, so an upright plug above it is tilted from it by the angle between those
// axes, acos(cos tilt_x cos tilt_y).
TEST(FixtureTilt, TiltsTheCavitysAxisAboutTheMatingFacesCentre) {
  WorldConfig c;
  c.grasp.kind = GraspKind::kRigid;      // the plug exactly upright in the jaws
  c.start.position = Vec3(0, 0, 0.005);  // m, above the mating face's centre
  c.receptacle.tilt_x = 0.4 * kDegree;
  c.receptacle.tilt_y = -0.3 * kDegree;
  Cell cell(c);
  const Vec3 axis = cell.layout().task_T_receptacle.orientation * Vec3::UnitZ();
  EXPECT_NEAR(axis.x(), std::sin(c.receptacle.tilt_y) * std::cos(c.receptacle.tilt_x), 1e-15);
  EXPECT_NEAR(axis.y(), -std::sin(c.receptacle.tilt_x), 1e-15);
  EXPECT_NEAR(cell.tilt(), std::acos(std::cos(c.receptacle.tilt_x) * std::cos(c.receptacle.tilt_y)),
              1e-9);
  // The mating face's centre stays where it was.
  EXPECT_EQ(cell.layout().task_T_receptacle.position.x(), 0.0);
  EXPECT_EQ(cell.layout().task_T_receptacle.position.y(), 0.0);
}

}  // namespace
}  // namespace smp::sim
