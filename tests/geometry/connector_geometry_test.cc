#include "smp/geometry/connector_geometry.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace smp::geometry {
namespace {

constexpr double kEps = 1e-12;  // m, rounding of the box arithmetic

const PartConfig kPart{};

DsubConfig config(DShell t, double clearance = 0.2e-3) {
  DsubConfig c;
  c.shell = t;
  c.clearance = clearance;
  return c;
}

ConnectorGeometry geometry(const DsubConfig& c) { return make_connector_geometry(kPart, c); }

Vec2 xy(const Vec3& p) { return Vec2(p.x(), p.y()); }

// Is p (owning frame) inside the box, up to tol (m)?
bool contains(const Box& b, const Vec3& p, double tol = kEps) {
  const Vec3 local = Eigen::AngleAxisd(-b.yaw, Vec3::UnitZ()) * (p - b.center);
  return (local.cwiseAbs() - b.half_size).maxCoeff() <= tol;
}

class Geometry : public ::testing::TestWithParam<DShell> {};

TEST_P(Geometry, PlugDMatchesTheSocketShellTable) {
  const ConnectorGeometry g = geometry(config(GetParam()));
  const DShellSize& table = connector_table(GetParam()).socket_shell;
  EXPECT_NEAR(g.plug.wide_width(), table.wide_width, kEps);
  EXPECT_NEAR(g.plug.height(), table.height, kEps);
  // The narrow side is shorter by the two flanks' lean over the height.
  const double lean = table.height * std::tan(10.0 * M_PI / 180.0);
  EXPECT_NEAR(g.plug.narrow_width(), table.wide_width - 2.0 * lean, kEps);
}

TEST_P(Geometry, FlankBoxesLeanTenDegreesOnTheFlanks) {
  const ConnectorGeometry g = geometry(config(GetParam()));
  for (int side : {1, 2}) {
    const std::array<Vec3, 8> c = g.plug_d[side].corners();
    // Corners 4..7 are on the box's +x face (its outer face for the +x flank), 0..3 on -x.
    const Vec3 low = side == 1 ? c[4] : c[0], high = side == 1 ? c[6] : c[2];
    const double lean = std::atan2(std::abs(high.x() - low.x()), high.y() - low.y());
    EXPECT_NEAR(lean, 10.0 * M_PI / 180.0, 1e-12) << side;
    EXPECT_GT(std::abs(high.x()), std::abs(low.x())) << "leans outward toward the wide side";
    const int flank = side == 1 ? 2 : 3;
    EXPECT_NEAR(g.plug.inside(flank, xy(low)), 0.0, kEps);
    EXPECT_NEAR(g.plug.inside(flank, xy(high)), 0.0, kEps);
  }
}

TEST_P(Geometry, PlugBoxesFillTheDAndStayInIt) {
  const ConnectorGeometry g = geometry(config(GetParam()));
  for (const Box& b : g.plug_d)
    for (const Vec3& p : b.corners())
      for (int i = 0; i < 4; ++i) ASSERT_GE(g.plug.inside(i, xy(p)), -kEps) << i;
  // Every point of the D is in a box but for a chamfer at each wide-side corner: the right
  // triangle between the flank box's top end and the corner, legs t and t tan(10 deg) for a
  // flank box t thick. Count the uncovered area on a 10 um grid near the flanks.
  const double h = g.plug.height(), cell = 10e-6;
  const double t = 2.0 * g.plug_d[1].half_size.x();
  const double from_x = 0.5 * g.plug.narrow_width() - 0.5e-3;
  double uncovered = 0.0;
  int checked = 0;
  for (double y = -0.5 * h + 0.5 * cell; y < 0.5 * h; y += cell) {
    for (double x = from_x + 0.5 * cell; x < g.plug.half_width_at(y); x += cell) {
      for (double sx : {-1.0, 1.0}) {
        const Vec3 p(sx * x, y, 0.5 * g.d_length);
        bool in = false;
        for (const Box& b : g.plug_d) in = in || contains(b, p);
        uncovered += in ? 0.0 : cell * cell;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100000);
  const double chamfers = 2.0 * 0.5 * t * t * std::tan(10.0 * M_PI / 180.0);
  EXPECT_NEAR(uncovered, chamfers, 0.05 * chamfers);
  // Away from the flanks the centre box covers the D.
  for (double y = -0.5 * h; y <= 0.5 * h; y += h / 20.0)
    for (double x = -from_x; x <= from_x; x += from_x / 50.0)
      ASSERT_TRUE(contains(g.plug_d[0], Vec3(x, y, 0.5 * g.d_length))) << x << " " << y;
}

TEST_P(Geometry, PlugFitsTheCavityWithHalfTheClearanceOnEachSide) {
  for (double clearance : {0.05e-3, 0.2e-3, 0.5e-3}) {
    const ConnectorGeometry g = geometry(config(GetParam(), clearance));
    for (int i = 0; i < 4; ++i) {
      double closest = 1.0;
      for (const Box& b : g.plug_d)
        for (const Vec3& p : b.corners()) closest = std::min(closest, g.cavity.inside(i, xy(p)));
      EXPECT_NEAR(closest, 0.5 * clearance, kEps) << "side " << i << ", clearance " << clearance;
    }
  }
}

TEST_P(Geometry, WallsNeverEnterTheCavityNorStandOutOfTheReceptacle) {
  const ConnectorGeometry g = geometry(config(GetParam()));
  for (int w = 0; w < 4; ++w) {
    // Some side of the cavity has the whole wall on its outer side.
    bool outside_a_side = false;
    for (int i = 0; i < 4; ++i) {
      double deepest = -1.0;
      for (const Vec3& p : g.walls[w].corners())
        deepest = std::max(deepest, g.cavity.inside(i, xy(p)));
      outside_a_side = outside_a_side || deepest <= kEps;
    }
    EXPECT_TRUE(outside_a_side) << "wall " << w;
    for (const Vec3& p : g.walls[w].corners())
      for (int i = 0; i < 4; ++i)
        EXPECT_GE(g.receptacle_outside.inside(i, xy(p)), -kEps) << "wall " << w << " side " << i;
    EXPECT_NEAR(g.walls[w].center.z() + g.walls[w].half_size.z(), 0.0, kEps) << "mating face";
    EXPECT_NEAR(g.walls[w].center.z() - g.walls[w].half_size.z(), -g.depth, kEps) << "floor";
  }
  EXPECT_NEAR(g.base.center.z() + g.base.half_size.z(), -g.depth, kEps);
}

TEST_P(Geometry, WallsCloseTheCavityAllAround) {
  DsubConfig c = config(GetParam());
  const ConnectorGeometry g = geometry(c);
  // Walk the cavity's outline; a point half a wall thickness outside it is in some wall.
  const double h = g.cavity.height(), tw = kPart.wall_thickness;
  int gaps = 0, checked = 0;
  auto probe = [&](const Vec2& p) {
    bool in = false;
    for (const Box& b : g.walls) in = in || contains(b, Vec3(p.x(), p.y(), -0.5 * g.depth));
    gaps += in ? 0 : 1;
    ++checked;
  };
  for (int k = 0; k <= 400; ++k) {
    const double s = k / 400.0;
    for (double y : {0.5 * h + 0.5 * tw, -0.5 * h - 0.5 * tw}) {  // beyond the long sides
      const double half = g.cavity.half_width_at(y > 0 ? 0.5 * h : -0.5 * h);
      probe(Vec2((2 * s - 1) * half, y));
    }
    const double y = (s - 0.5) * h;  // beyond the flanks, normal to them
    for (int flank : {2, 3}) {
      const Vec2 on(flank == 2 ? g.cavity.half_width_at(y) : -g.cavity.half_width_at(y), y);
      probe(on + 0.5 * tw * g.cavity.normal[flank]);
    }
  }
  EXPECT_EQ(checked, 4 * 401);
  EXPECT_EQ(gaps, 0);
}

TEST_P(Geometry, CavityLiesBetweenTheTwoShellsOfTheTable) {
  const DConnectorTable& t = connector_table(GetParam());
  const ConnectorGeometry g = geometry(config(GetParam()));
  EXPECT_GT(g.cavity.wide_width(), t.socket_shell.wide_width);
  EXPECT_LT(g.cavity.wide_width(), t.pin_shell.wide_width);
  EXPECT_GT(g.cavity.height(), t.socket_shell.height);
  EXPECT_LT(g.cavity.height(), t.pin_shell.height);
  EXPECT_NEAR(g.cavity.height() - g.plug.height(), 0.2e-3, kEps);
}

TEST_P(Geometry, HousingSitsOnTheDAndTheGraspIsItsCentre) {
  const ConnectorGeometry g = geometry(config(GetParam()));
  EXPECT_NEAR(g.housing.center.z() - g.housing.half_size.z(), g.d_length, kEps);
  EXPECT_GT(g.d_length, g.depth);  // a seated plug's housing stays off the wall tops
  EXPECT_EQ(g.grasp_point(), g.housing.center);
  // The centre box reaches the tip; the flank boxes stop a lead-in short of it.
  EXPECT_NEAR(g.plug_d[0].center.z() - g.plug_d[0].half_size.z(), 0.0, kEps);
  EXPECT_GT(g.flank_lead_in, 0.0);
  EXPECT_LT(g.flank_lead_in, 0.5e-3);
  for (int i : {1, 2})
    EXPECT_NEAR(g.plug_d[i].center.z() - g.plug_d[i].half_size.z(), g.flank_lead_in, kEps);
  for (const Box& b : g.plug_d) EXPECT_NEAR(b.center.z() + b.half_size.z(), g.d_length, kEps);
}

constexpr DShell kShells[] = {DShell::kE, DShell::kA, DShell::kB, DShell::kC, DShell::kD};

INSTANTIATE_TEST_SUITE_P(Shells, Geometry, ::testing::ValuesIn(kShells), [](const auto& info) {
  std::string name = connector_table(info.param).name;
  std::erase(name, '-');
  return name;
});

TEST(Geometry, TablesNameTheShellSizesAndTheirContacts) {
  const char sizes[] = {'E', 'A', 'B', 'C', 'D'};
  const int contacts[] = {9, 15, 25, 37, 50};  // standard density
  for (int i = 0; i < 5; ++i) {
    const DConnectorTable& t = connector_table(kShells[i]);
    EXPECT_EQ(t.shell, kShells[i]);
    EXPECT_EQ(t.shell_size, sizes[i]);
    EXPECT_EQ(t.contacts, contacts[i]);
    EXPECT_EQ(t.name, fmt::format("D{}-{}", sizes[i], contacts[i]));
  }
  // Shells E, A, B and C differ in length only (two rows of contacts): the same heights, each
  // longer than the one before; D has three rows: taller, and shorter than C.
  for (int i = 1; i < 4; ++i) {
    const DConnectorTable &t = connector_table(kShells[i]),
                          &before = connector_table(kShells[i - 1]);
    EXPECT_EQ(t.socket_shell.height, before.socket_shell.height);
    EXPECT_EQ(t.pin_shell.height, before.pin_shell.height);
    EXPECT_GT(t.socket_shell.wide_width, before.socket_shell.wide_width + 8e-3);
    EXPECT_GT(t.flange_width, before.flange_width + 8e-3);
  }
  const DConnectorTable &c = connector_table(DShell::kC), &d = connector_table(DShell::kD);
  EXPECT_GT(d.socket_shell.height, c.socket_shell.height + 2.5e-3);
  EXPECT_LT(d.socket_shell.wide_width, c.socket_shell.wide_width);
  EXPECT_GT(d.flange_height, c.flange_height);
}

TEST(Geometry, EveryShellsSocketShellFitsItsPinShellByTheSameMargin) {
  // The socket (female) shell slides inside the pin (male) shell: 0.62 to 0.66 mm narrower and
  // 0.40 mm lower for every shell (the D shell's pair is derived from that; see the table).
  for (DShell shell : kShells) {
    const DConnectorTable& t = connector_table(shell);
    EXPECT_NEAR(t.pin_shell.wide_width - t.socket_shell.wide_width, 0.64e-3, 0.021e-3) << t.name;
    EXPECT_NEAR(t.pin_shell.height - t.socket_shell.height, 0.40e-3, 1e-9) << t.name;
  }
}

TEST(Geometry, RejectsANonPositiveClearance) {
  EXPECT_THROW(geometry(config(DShell::kE, 0.0)), std::invalid_argument);
  EXPECT_THROW(geometry(config(DShell::kE, -1e-4)), std::invalid_argument);
}

}  // namespace
}  // namespace smp::geometry
