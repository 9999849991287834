// Issue 4: a scripted straight insertion with zero pose error seats (ground truth), for both
// D-sub shells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "cell_support.h"
#include "smp/geometry/connector_geometry.h"

namespace smp::sim {
namespace {

class Insertion : public ::testing::TestWithParam<geometry::DShell> {};

TEST_P(Insertion, StraightDownWithZeroErrorSeats) {
  WorldConfig c;
  c.dsub.shell = GetParam();
  c.start.position = Vec3(0, 0, 0.005);  // 5 mm above the mating face, on the cavity's axis
  Cell cell(c);
  const double face = test::face_z(cell);
  // Down at 5 mm/s until the set point is past the full depth by what makes the grasp springs
  // push the plug onto the floor with 10 N more than the pins' friction, then hold.
  const double pins = c.dsub.pin_force_per_contact * geometry::connector_table(GetParam()).contacts;
  const double stop_z = face - c.dsub.depth - (pins + 10.0) / c.grasp.linear_stiffness;
  double most_pin_force = 0.0;
  bool seated_early = false;
  test::run(cell, 3.0, [&](const RobotState& s, bool&) {
    most_pin_force = std::max(most_pin_force, cell.pin_force());
    seated_early = seated_early || (cell.seated() && cell.insertion_depth() < 1e-3);
    const bool going = cell.servo().pose().position.z() > stop_z;
    return going ? test::task_velocity(s, Vec3(0, 0, -0.005)) : Twist::Zero();
  });
  EXPECT_FALSE(seated_early);
  EXPECT_TRUE(cell.finite());
  EXPECT_TRUE(cell.seated()) << "depth " << cell.insertion_depth() << " m, tilt " << cell.tilt();
  EXPECT_NEAR(cell.insertion_depth(), c.dsub.depth, c.truth.seated_depth_tolerance);
  EXPECT_LT(cell.tilt(), 0.01);
  // The pins were felt on the way in, at their full friction.
  EXPECT_NEAR(most_pin_force, pins, 1e-9);
  // And the plug stands on the cavity's floor (with what the pins' friction leaves of the push).
  EXPECT_GT(cell.contact_force().z(), 0.5);
  std::printf("[ insertion %s ] depth %.4f mm (full %.1f mm), tilt %.2e rad, floor force %.2f N\n",
              geometry::connector_table(GetParam()).name, cell.insertion_depth() * 1e3,
              c.dsub.depth * 1e3, cell.tilt(), cell.contact_force().z());
}

TEST(Insertion, PlugBesideTheCavityIsNotInserted) {
  WorldConfig c;
  c.start.position = Vec3(0, 0.0101, -0.003);  // beside the wide wall, tip below the face
  Cell cell(c);
  test::settle(cell, 0.1);
  EXPECT_EQ(cell.insertion_depth(), 0.0);
  EXPECT_FALSE(cell.seated());
}

INSTANTIATE_TEST_SUITE_P(Shells, Insertion,
                         ::testing::Values(geometry::DShell::kE, geometry::DShell::kA,
                                           geometry::DShell::kB, geometry::DShell::kC,
                                           geometry::DShell::kD),
                         [](const auto& info) {
                           std::string name = geometry::connector_table(info.param).name;
                           std::erase(name, '-');
                           return name;
                         });

}  // namespace
}  // namespace smp::sim
