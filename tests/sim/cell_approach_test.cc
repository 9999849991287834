// Issue 4: no tunnelling or explosion. Guarded approaches at 0.05, 0.2 and 0.5 m/s onto the
// receptacle's walls stay finite, with bounded forces, and stop outside the walls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "cell_support.h"
#include "smp/geometry/connector_geometry.h"

namespace smp::sim {
namespace {

struct Approach {
  double speed;   // m/s
  bool sideways;  // false: down onto the wide wall's top; true: -y onto its outer face
};

class Approaches : public ::testing::TestWithParam<Approach> {};

TEST_P(Approaches, StayFiniteBoundedAndOutsideTheWall) {
  const Approach a = GetParam();
  WorldConfig c;
  // Far enough to reach the speed at the servo's acceleration limit (v^2 / 2a, 12.5 mm at
  // 0.5 m/s), plus 10 mm.
  const double run_up = a.speed * a.speed / (2.0 * c.servo.max_linear_acceleration) + 0.01;
  const geometry::ConnectorGeometry g = geometry::make_connector_geometry(c.part, c.dsub);
  const double wall_face = g.receptacle_outside.offset[0];  // outer face of the wide wall, y
  const double plug_half = 0.5 * g.plug.height();
  const Vec3 direction = a.sideways ? Vec3(0, -1, 0) : Vec3(0, 0, -1);
  c.start.position = a.sideways ? Vec3(0, wall_face + plug_half + run_up, -0.003)
                                : Vec3(0, 0.5 * (g.cavity.offset[0] + wall_face), run_up);
  Cell cell(c);
  const double face = test::face_z(cell);
  // A guarded move: full speed until the sensor feels 5 N, then a zero reference (the servo
  // brakes at its acceleration limit).
  bool touched = false;
  double peak = 0.0, deepest_into_wall = 0.0, speed_at_contact = 0.0;
  int finite_cycles = 0;
  test::run(cell, 0.5 + run_up / a.speed, [&](const RobotState& s, bool&) {
    finite_cycles += cell.finite();
    peak = std::max(peak, cell.contact_force().norm());
    const Vec3 tip = cell.part_pose().position;
    // How far the plug's face is past the wall's surface (>0: inside the wall).
    const double into = a.sideways ? (wall_face + cell.layout().task_T_receptacle.position.y()) -
                                         (tip.y() - plug_half)
                                   : face - tip.z();
    deepest_into_wall = std::max(deepest_into_wall, into);
    const double pushing =
        -test::environment(cell, s).force().dot(s.task_T_tool.rotation().transpose() * direction);
    if (!touched && pushing > 5.0) {
      touched = true;
      speed_at_contact = s.twist.linear().norm();
    }
    return touched ? Twist::Zero() : test::task_velocity(s, a.speed * direction);
  });
  const int cycles = static_cast<int>((0.5 + run_up / a.speed) / test::kCycle + 0.5);
  EXPECT_TRUE(touched);
  EXPECT_EQ(finite_cycles, cycles);
  EXPECT_GT(speed_at_contact, 0.9 * a.speed);
  // Bounded: the impact stops the part's momentum within about the contact's time constant,
  // then the friction hold caps the push; an unstable contact gives kN spikes instead.
  const double tc = contact_timeconst(c.physics);
  EXPECT_LT(peak, c.grasp.slip_force + 4.0 * c.part.mass * a.speed / tc);
  // Outside: tunnelling would take the plug past the wall's mid-plane; it never gets a quarter
  // of the way, and it comes to rest on the surface (the soft contact's static penetration).
  EXPECT_LT(deepest_into_wall, 0.25 * c.part.wall_thickness);
  EXPECT_LT(cell.penetration(), 1e-5);
  EXPECT_GT(cell.contacts(), 0);
  EXPECT_EQ(cell.mujoco_warnings(), 0);
  std::printf(
      "[ approach %.2f m/s %s ] speed at contact %.3f m/s, peak %.1f N, deepest %.3f mm, "
      "final penetration %.4f mm, slip %.2f mm, final force %.2f N\n",
      a.speed, a.sideways ? "sideways" : "down", speed_at_contact, peak, deepest_into_wall * 1e3,
      cell.penetration() * 1e3, cell.grasp_slip().head<3>().norm() * 1e3,
      cell.contact_force().norm());
}

INSTANTIATE_TEST_SUITE_P(Speeds, Approaches,
                         ::testing::Values(Approach{0.05, false}, Approach{0.2, false},
                                           Approach{0.5, false}, Approach{0.05, true},
                                           Approach{0.2, true}, Approach{0.5, true}),
                         [](const auto& info) {
                           const int mm_s = static_cast<int>(info.param.speed * 1000 + 0.5);
                           return std::string(info.param.sideways ? "Sideways" : "Down") +
                                  std::to_string(mm_s) + "mmps";
                         });

}  // namespace
}  // namespace smp::sim
