#include "smp/geometry/peg_geometry.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace smp::geometry {
namespace {

constexpr double kPegEps = 1e-12;  // m, rounding of the box arithmetic

Vec2 peg_xy(const Vec3& p) { return Vec2(p.x(), p.y()); }

const Shape* find(const std::vector<Shape>& shapes, const std::string& name) {
  for (const Shape& s : shapes)
    if (s.name == name) return &s;
  return nullptr;
}

int count_prefix(const std::vector<Shape>& shapes, const std::string& prefix) {
  int n = 0;
  for (const Shape& s : shapes) n += s.name.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

// A shape's corners, owner frame: a box's 8, a convex mesh's vertices.
std::vector<Vec3> corners(const Shape& s) {
  std::vector<Vec3> v;
  if (s.kind == Shape::Kind::kConvexMesh) {
    for (const Vec3& p : s.vertices) v.push_back(s.position + p);
  } else {
    for (int sx : {-1, 1})
      for (int sy : {-1, 1})
        for (int sz : {-1, 1})
          v.push_back(s.position + s.orientation * Vec3(sx, sy, sz).cwiseProduct(s.half_size));
  }
  return v;
}

// A box or convex mesh as the facets of its convex hull (n . p <= offset, n the outward unit
// normal; owner frame), found by brute force: every plane through three corners that has all
// the others on one side.
struct Solid {
  std::string name;
  std::vector<Vec3> normals;
  std::vector<double> offsets;  // m
  Vec3 centre = Vec3::Zero();   // m, of the bounding sphere
  double radius = 0.0;          // m
};
Solid solid(const Shape& s) {
  const std::vector<Vec3> v = corners(s);
  Solid out;
  out.name = s.name;
  for (const Vec3& p : v) out.centre += p / static_cast<double>(v.size());
  for (const Vec3& p : v) out.radius = std::max(out.radius, (p - out.centre).norm());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j)
      for (std::size_t k = j + 1; k < v.size(); ++k) {
        Vec3 n = (v[j] - v[i]).cross(v[k] - v[i]);
        if (n.norm() < 1e-16) continue;  // m^2: three corners in a line
        n.normalize();
        double above = 0.0, below = 0.0;  // m, the farthest corners off the plane either way
        for (const Vec3& p : v) {
          above = std::max(above, n.dot(p - v[i]));
          below = std::max(below, -n.dot(p - v[i]));
        }
        if (above > kPegEps && below > kPegEps) continue;  // corners on both sides: not a facet
        if (above > kPegEps) n = -n;
        bool known = false;
        for (const Vec3& m : out.normals) known = known || m.dot(n) > 1.0 - 1e-9;
        if (known) continue;
        out.normals.push_back(n);
        out.offsets.push_back(n.dot(v[i]));
      }
  return out;
}
std::vector<Solid> solids(const std::vector<Shape>& shapes) {  // all but the cylinders
  std::vector<Solid> out;
  for (const Shape& s : shapes)
    if (s.kind != Shape::Kind::kCylinder) out.push_back(solid(s));
  return out;
}

// Is p (owner frame) inside the solid, up to tol (m)?
bool contains(const Solid& s, const Vec3& p, double tol = kPegEps) {
  if ((p - s.centre).norm() > s.radius + tol) return false;
  for (std::size_t i = 0; i < s.normals.size(); ++i)
    if (s.normals[i].dot(p) > s.offsets[i] + tol) return false;
  return true;
}
bool in_any(const std::vector<Solid>& solids, const Vec3& p, double tol = kPegEps) {
  for (const Solid& s : solids)
    if (contains(s, p, tol)) return true;
  return false;
}

// The facet of a sector whose outward normal is `normal` (unit, owner frame), or -1.
int facet(const Solid& s, const Vec3& normal) {
  for (std::size_t i = 0; i < s.normals.size(); ++i)
    if (s.normals[i].dot(normal) > 1.0 - 1e-12) return static_cast<int>(i);
  return -1;
}

// m, the distance from the axis of a sector's wall, the facet facing the axis (outward normal
// -radial, radial the unit horizontal direction away from the axis), or NaN if it has none.
double wall_apothem(const Solid& s, const Vec2& radial) {
  const int i = facet(s, Vec3(-radial.x(), -radial.y(), 0.0));
  return i < 0 ? std::nan("") : -s.offsets[i];
}

const Solid* find(const std::vector<Solid>& solids, const std::string& name) {
  for (const Solid& s : solids)
    if (s.name == name) return &s;
  return nullptr;
}

double lowest(const std::vector<Shape>& shapes) {
  double z = std::numeric_limits<double>::infinity();
  for (const Shape& s : shapes) {
    if (s.kind == Shape::Kind::kConvexMesh) {
      for (const Vec3& v : s.vertices) z = std::min(z, s.position.z() + v.z());
    } else if (s.kind == Shape::Kind::kCylinder) {
      z = std::min(z, s.position.z() - s.half_size.z());  // upright cylinders only here
    } else {
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          for (int sz : {-1, 1})
            z = std::min(
                z, (s.position + s.orientation * Vec3(sx, sy, sz).cwiseProduct(s.half_size)).z());
    }
  }
  return z;
}
double highest(const std::vector<Shape>& shapes) {  // boxes and meshes
  double z = -std::numeric_limits<double>::infinity();
  for (const Shape& s : shapes)
    for (const Vec3& p : corners(s)) z = std::max(z, p.z());
  return z;
}

RoundPegConfig round_config(double clearance) {
  RoundPegConfig c;
  c.clearance = clearance;
  return c;
}

TEST(RoundHoleWallCount, IsTheSmallestCountWithinATenthOfTheClearance) {
  EXPECT_EQ(round_hole_wall_count(5.025e-3, 0.05e-3), 71);  // 10 mm peg, 0.05 mm clearance
  EXPECT_EQ(round_hole_wall_count(5.01e-3, 0.02e-3), 112);  // 10 mm peg, 0.02 mm clearance
  EXPECT_EQ(round_hole_wall_count(1e-3, 10e-3), kMinRoundHoleWalls);  // the floor
  for (double R : {1e-3, 5e-3, 20e-3})
    for (double c : {0.01e-3, 0.05e-3, 0.2e-3, 1e-3}) {
      const int n = round_hole_wall_count(R, c);
      EXPECT_LE(R * (1.0 / std::cos(M_PI / n) - 1.0), 0.1 * c) << R << " " << c;
      if (n > kMinRoundHoleWalls) {
        EXPECT_GT(R * (1.0 / std::cos(M_PI / (n - 1)) - 1.0), 0.1 * c) << R << " " << c;
      }
    }
  EXPECT_THROW(round_hole_wall_count(5e-3, 0.0), std::invalid_argument);
}

TEST(RoundPegGeometry, NameDepthAndOutline) {
  const PartGeometry g = make_round_peg_geometry(PartConfig{}, round_config(0.05e-3));
  EXPECT_EQ(g.name, "round peg 10 mm, clearance 0.05 mm");
  EXPECT_DOUBLE_EQ(g.depth, 10e-3);
  const double R = 5.025e-3;
  EXPECT_DOUBLE_EQ(g.outline.radius, R);
  EXPECT_TRUE(g.outline.contains(Vec2(0.999 * R, 0)));
  EXPECT_FALSE(g.outline.contains(Vec2(0, 1.001 * R)));
}

class RoundHole : public ::testing::TestWithParam<double> {};  // clearance, m

TEST_P(RoundHole, WallsAreTangentToTheHoleCircleWithinATenthOfTheClearance) {
  const double c = GetParam();
  const PartGeometry g = make_round_peg_geometry(PartConfig{}, round_config(c));
  const double R = 0.5 * (10e-3 + c);
  const int n = round_hole_wall_count(R, c);
  ASSERT_EQ(count_prefix(g.fixture, "sector_"), n);
  const std::vector<Solid> fixture = solids(g.fixture);
  std::vector<Vec2> normals;  // of the walls, away from the axis
  for (int i = 0; i < n; ++i) {
    const Solid* sector = find(fixture, "sector_" + std::to_string(i));
    ASSERT_NE(sector, nullptr) << i;
    const Vec2 radial(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n));
    EXPECT_NEAR(wall_apothem(*sector, radial), R, kPegEps) << i;
    normals.push_back(radial);
  }
  // The polygon's vertices: where neighbouring faces' planes meet, horizontally.
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = normals[i], b = normals[(i + 1) % n];
    Eigen::Matrix2d m;
    m << a.transpose(), b.transpose();
    const Vec2 vertex = m.inverse() * Vec2(R, R);
    worst = std::max(worst, vertex.norm() - R);
  }
  EXPECT_LE(worst, 0.1 * c);
  EXPECT_GT(worst, 0.05 * c) << "no finer than it needs to be";
}

TEST_P(RoundHole, SectorsLeaveNoGapAndStayOutOfTheHole) {
  const double c = GetParam();
  const PartConfig part;
  RoundPegConfig cfg = round_config(c);
  cfg.hole_chamfer_width = 0.0;  // walls from the mating face down
  const PartGeometry g = make_round_peg_geometry(part, cfg);
  const double R = 0.5 * (10e-3 + c);
  const int n = round_hole_wall_count(R, c);
  const double vertex = R / std::cos(M_PI / n);
  const double t = part.wall_thickness;
  const std::vector<Solid> fixture = solids(g.fixture);
  int in_band = 0, in_hole = 0;
  // Polar grid over three faces (1000 angles each; the ring is the same all round), radii from
  // inside the hole's circle to past the vertices, and across the band out to the circle R + t.
  for (int k = 0; k < 3000; ++k) {
    const double a = 2.0 * M_PI / n * (k + 0.5) / 1000 - M_PI / n;
    for (double rho = R - 2e-6; rho < R + 0.999 * t; rho += 2.5e-6) {
      const Vec3 p(rho * std::cos(a), rho * std::sin(a), -0.5 * cfg.depth);
      double reach = -1.0;  // max over faces of n_i . p: inside the polygon while < R
      for (int i = 0; i < n; ++i) reach = std::max(reach, std::cos(a - 2 * M_PI * i / n) * rho);
      const bool in = in_any(fixture, p);
      if (reach < R - kPegEps) {
        ++in_hole;
        ASSERT_FALSE(in) << "a sector in the hole at " << a << " rad, " << rho << " m";
      } else if (reach > R + kPegEps) {
        ++in_band;
        ASSERT_TRUE(in) << "a gap in the wall at " << a << " rad, " << rho << " m";
      }
    }
  }
  EXPECT_GT(in_band, 1000000);
  EXPECT_GT(in_hole, 1000);
  EXPECT_LT(vertex - R, 2e-6 + 0.1 * c);  // the grid reached past the vertices
}

INSTANTIATE_TEST_SUITE_P(Clearances, RoundHole, ::testing::Values(0.05e-3, 0.02e-3, 1e-3));

TEST(RoundPegGeometry, HoleChamferIsEachSectorsCone) {
  const PartConfig part;
  RoundPegConfig cfg = round_config(0.05e-3);
  cfg.hole_chamfer_width = 0.5e-3;
  cfg.hole_chamfer_angle = 30.0 * kDegree;
  const PartGeometry g = make_round_peg_geometry(part, cfg);
  const double R = 5.025e-3, w = 0.5e-3, hc = w / std::tan(30.0 * kDegree);
  const double t = part.wall_thickness;
  const int n = round_hole_wall_count(R, cfg.clearance);
  ASSERT_EQ(count_prefix(g.fixture, "sector_"), n);
  const std::vector<Solid> fixture = solids(g.fixture);
  for (int i = 0; i < n; ++i) {
    const Solid& sector = *find(fixture, "sector_" + std::to_string(i));
    const Vec2 radial(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n));
    const Vec3 out(radial.x(), radial.y(), 0.0);
    // The chamfer: the facet facing the axis and up at 30 deg from the axis, from the wall's
    // top (R, -hc) to the mating face (R + w, 0) in (radial, z).
    const int cone =
        facet(sector, -std::cos(30.0 * kDegree) * out + std::sin(30.0 * kDegree) * Vec3::UnitZ());
    ASSERT_GE(cone, 0) << i;
    EXPECT_NEAR(sector.normals[cone].dot(R * out - hc * Vec3::UnitZ()), sector.offsets[cone], kPegEps);
    EXPECT_NEAR(sector.normals[cone].dot((R + w) * out), sector.offsets[cone], kPegEps);
    // The wall below it at R, the mating face on top, the outside at R + w + t, the floor.
    EXPECT_NEAR(wall_apothem(sector, radial), R, kPegEps) << i;
    const int top = facet(sector, Vec3::UnitZ()), outside = facet(sector, out);
    const int bottom = facet(sector, -Vec3::UnitZ());
    ASSERT_GE(top, 0);
    ASSERT_GE(outside, 0);
    ASSERT_GE(bottom, 0);
    EXPECT_NEAR(sector.offsets[top], 0.0, kPegEps);
    EXPECT_NEAR(sector.offsets[outside], R + w + t, kPegEps);
    EXPECT_NEAR(-sector.offsets[bottom], -cfg.depth, kPegEps);
    // the two radial sides (the neighbours' seams) and nothing else
    EXPECT_EQ(sector.normals.size(), 7u) << i;
  }
  EXPECT_LE(highest(g.fixture), kPegEps) << "nothing above the mating face";
  // No gap between the cone and the block's outside: a radial section through a face's middle
  // and through a vertex, from the cone out to the outer face, every 5 um.
  int checked = 0;
  for (double a : {0.0, M_PI / n})
    for (double z = -hc - 0.2e-3; z < -1e-9; z += 5e-6) {
      const double cone = z > -hc ? R + w * (1.0 + z / hc) : R;
      const double outer = R + w + 0.99 * t;
      for (double rho = cone / std::cos(a) + 1e-9; rho < outer; rho += 5e-6, ++checked)
        ASSERT_TRUE(in_any(fixture, Vec3(rho * std::cos(a), rho * std::sin(a), z)))
            << a << " rad, " << rho << " m, " << z << " m";
      // and the cone's inside is open
      ASSERT_FALSE(in_any(fixture, Vec3(0.999 * cone, 0, z), 0.0)) << z;
    }
  EXPECT_GT(checked, 10000);
}

TEST(RoundPegGeometry, BlindHoleStandsOnItsBase) {
  const PartConfig part;
  const PartGeometry g = make_round_peg_geometry(part, round_config(0.05e-3));
  const Shape* base = find(g.fixture, "base");
  ASSERT_NE(base, nullptr);
  EXPECT_EQ(count_prefix(g.fixture, "leg_"), 0);
  EXPECT_NEAR(base->position.z() + base->half_size.z(), -10e-3, kPegEps) << "the floor at depth";
  EXPECT_DOUBLE_EQ(g.mating_face_height, 10e-3 + part.base_thickness);
  EXPECT_NEAR(lowest(g.fixture), -g.mating_face_height, kPegEps) << "on the table";
  // The floor covers the hole and the walls.
  EXPECT_GT(base->half_size.x(), 5.025e-3 + 0.5e-3 + part.wall_thickness);
}

TEST(RoundPegGeometry, ThroughHoleStandsOnLegsClearOfThePeg) {
  const PartConfig part;
  RoundPegConfig cfg = round_config(0.05e-3);
  cfg.through = true;
  const PartGeometry g = make_round_peg_geometry(part, cfg);
  EXPECT_EQ(find(g.fixture, "base"), nullptr);
  ASSERT_EQ(count_prefix(g.fixture, "leg_"), 4);
  EXPECT_DOUBLE_EQ(g.depth, cfg.depth) << "seated: flush with the plate's bottom face";
  EXPECT_NEAR(lowest(g.fixture), -g.mating_face_height, kPegEps) << "on the table";
  // Pushed past seated until the grip meets the mating face, the tip is still above the table.
  const double deepest =
      lowest(g.plug) + (find(g.plug, "grip")->position.z() - find(g.plug, "grip")->half_size.z());
  EXPECT_LT(deepest, g.mating_face_height - 1e-3);
  // The legs stand out of the hole's column (a tenth of the clearance past the circle).
  for (int i = 0; i < 4; ++i) {
    const Shape& leg = *find(g.fixture, "leg_" + std::to_string(i));
    EXPECT_GT(peg_xy(leg.position).norm() - std::sqrt(2.0) * leg.half_size.x(),
              5.025e-3 + 0.1 * cfg.clearance);
  }
}

TEST(RoundPegGeometry, PlugIsAPegUnderItsGrip) {
  const PartGeometry g = make_round_peg_geometry(PartConfig{}, round_config(0.05e-3));
  ASSERT_EQ(g.plug.size(), 2u);
  const Shape& peg = *find(g.plug, "peg");
  EXPECT_EQ(peg.kind, Shape::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(peg.half_size.x(), 5e-3);
  EXPECT_NEAR(lowest(g.plug), 0.0, kPegEps) << "the tip at the plug frame's origin";
  const Shape& grip = *find(g.plug, "grip");
  const double grip_bottom = grip.position.z() - grip.half_size.z();
  EXPECT_NEAR(grip.position.z() + grip.half_size.z(), 20e-3, kPegEps) << "length, tip to top";
  EXPECT_GT(grip_bottom - g.depth, 0.5e-3) << "seated, the grip clears the mating face";
  EXPECT_GT(grip.half_size.x(), 5.025e-3 + 0.5e-3) << "wider than the hole and its chamfer";
  EXPECT_DOUBLE_EQ(g.grasp_point.z(), 0.5 * (g.depth + 20e-3));
  EXPECT_GT(g.grasp_point.z(), grip_bottom) << "the jaws on the grip";
  EXPECT_DOUBLE_EQ(g.inertia_box.z(), 20e-3 - g.depth);
}

TEST(RoundPegGeometry, TipChamferIsAnInscribedFrustum) {
  RoundPegConfig cfg = round_config(0.05e-3);
  cfg.peg_chamfer_width = 0.4e-3;
  cfg.peg_chamfer_angle = 45.0 * kDegree;
  const PartGeometry g = make_round_peg_geometry(PartConfig{}, cfg);
  const Shape& tip = *find(g.plug, "tip");
  ASSERT_EQ(tip.kind, Shape::Kind::kConvexMesh);
  const int m = round_peg_tip_vertex_count(5e-3, cfg.clearance);
  ASSERT_EQ(tip.vertices.size(), 2u * m);
  for (int k = 0; k < m; ++k) {
    EXPECT_NEAR(peg_xy(tip.vertices[k]).norm(), 5e-3 - 0.4e-3, kPegEps);
    EXPECT_NEAR(tip.vertices[k].z(), 0.0, kPegEps);
    EXPECT_NEAR(peg_xy(tip.vertices[m + k]).norm(), 5e-3, kPegEps);
    EXPECT_NEAR(tip.vertices[m + k].z(), 0.4e-3, kPegEps);
  }
  // The polygon's sides dip inside the circle by at most a tenth of the clearance.
  EXPECT_LE(5e-3 * (1.0 - std::cos(M_PI / m)), 0.1 * cfg.clearance);
  const Shape& peg = *find(g.plug, "peg");
  EXPECT_NEAR(peg.position.z() - peg.half_size.z(), 0.4e-3, kPegEps) << "the cylinder above it";
}

TEST(RoundPegFreePlay, MatchesTheBuiltPolygon) {
  for (double c : {0.05e-3, 1e-3}) {
    const RoundPegConfig cfg = round_config(c);
    const PartGeometry g = make_round_peg_geometry(PartConfig{}, cfg);
    const int n = round_hole_wall_count(0.5 * (10e-3 + c), c);
    // From the built walls: the farthest the axis goes along u before the peg's circle meets a
    // wall's face is min over faces facing u of (apothem - r) / (n . u), n the wall's normal away
    // from the axis.
    std::vector<std::pair<Vec2, double>> walls;  // (n, apothem)
    for (const Solid& sector : solids(g.fixture)) {
      for (std::size_t i = 0; i < sector.normals.size(); ++i) {
        const Vec3& m = sector.normals[i];
        const double a = -sector.offsets[i];                          // the facet at -m . p = a
        if (std::abs(m.z()) < 1e-12 && a > 4e-3 && a < 5.025e-3 + c)  // facing the axis
          walls.emplace_back(-peg_xy(m), a);
      }
    }
    ASSERT_EQ(walls.size(), static_cast<std::size_t>(n));
    auto travel = [&](const Vec2& u) {
      double s = std::numeric_limits<double>::infinity();
      for (const auto& [normal, a] : walls)
        if (normal.dot(u) > 1e-9) s = std::min(s, (a - 5e-3) / normal.dot(u));
      return s;
    };
    for (double a = 0.0; a < 2 * M_PI; a += 0.01) {
      const Vec2 u(std::cos(a), std::sin(a));
      EXPECT_NEAR(round_peg_free_play(cfg, a), travel(u) + travel(-u), 1e-12) << c << " " << a;
    }
    // Odd N: across a face one way is across a vertex the other way.
    const double h = 0.5 * c, v = h / std::cos(M_PI / n);
    EXPECT_NEAR(round_peg_free_play(cfg, 0.0), n % 2 ? h + v : 2 * h, 1e-15);
  }
}

// The rectangular peg.

RectPegConfig rect_config(double clearance) {
  RectPegConfig c;
  c.width = 12e-3;
  c.length = 8e-3;
  c.clearance = clearance;
  return c;
}

TEST(RectPegGeometry, WallsChamferAndOutline) {
  const PartConfig part;
  const RectPegConfig cfg = rect_config(0.05e-3);
  const PartGeometry g = make_rect_peg_geometry(part, cfg);
  EXPECT_EQ(g.name, "rect peg 12 x 8 mm, clearance 0.05 mm");
  const double A = 6.025e-3, B = 4.025e-3, w = 0.5e-3, hc = 0.5e-3, t = part.wall_thickness;
  const std::array<std::tuple<const char*, double, Vec2>, 4> sides{{{"px", A, Vec2(1, 0)},
                                                                    {"py", B, Vec2(0, 1)},
                                                                    {"nx", A, Vec2(-1, 0)},
                                                                    {"ny", B, Vec2(0, -1)}}};
  const std::vector<Solid> fixture = solids(g.fixture);
  for (const auto& [side, offset, radial] : sides) {
    const std::string k = side;
    const Solid& sector = *find(fixture, "sector_" + k);
    EXPECT_NEAR(wall_apothem(sector, radial), offset, kPegEps) << k;
    const Vec3 out(radial.x(), radial.y(), 0.0);
    const int cone = facet(sector, Vec3(-out + Vec3::UnitZ()).normalized());  // 45 deg
    ASSERT_GE(cone, 0) << k;
    EXPECT_NEAR(sector.normals[cone].dot(offset * out - hc * Vec3::UnitZ()), sector.offsets[cone],
                kPegEps)
        << k;
    EXPECT_NEAR(sector.normals[cone].dot((offset + w) * out), sector.offsets[cone], kPegEps) << k;
    EXPECT_NEAR(sector.offsets[facet(sector, out)], offset + w + t, kPegEps) << k;
  }
  EXPECT_EQ(g.fixture.size(), 5u) << "4 sectors, the base";
  EXPECT_LE(highest(g.fixture), kPegEps);
  // The walls overlap at the corners, the hole is open, the band closed, at every height.
  for (double z : {-0.1e-3, -0.4e-3, -0.6e-3, -5e-3, -9.9e-3}) {
    for (const Vec2& s : {Vec2(1, 1), Vec2(-1, 1), Vec2(-1, -1), Vec2(1, -1)}) {
      const double inset = z > -hc ? w * (1.0 + z / hc) : 0.0;  // the bevel's
      EXPECT_TRUE(in_any(fixture, Vec3(s.x() * (A + inset + 0.5 * t - 1e-6),
                                       s.y() * (B + inset + 0.5 * t - 1e-6), z)))
          << z;
      EXPECT_FALSE(
          in_any(fixture, Vec3(s.x() * (A + inset - 1e-6), s.y() * (B + inset - 1e-6), z), 0.0))
          << z;
    }
  }
  EXPECT_TRUE(g.outline.contains(Vec2(0.999 * A, 0.999 * B)));
  EXPECT_FALSE(g.outline.contains(Vec2(1.001 * A, 0)));
  EXPECT_FALSE(g.outline.contains(Vec2(0, -1.001 * B)));
  const Shape& peg = *find(g.plug, "peg");
  EXPECT_EQ(peg.kind, Shape::Kind::kBox);
  EXPECT_DOUBLE_EQ(peg.half_size.x(), 6e-3);
  EXPECT_DOUBLE_EQ(peg.half_size.y(), 4e-3);
  EXPECT_NEAR(lowest(g.plug), 0.0, kPegEps);
}

TEST(RectPegGeometry, TipChamferFrustumAndThroughHole) {
  RectPegConfig cfg = rect_config(0.05e-3);
  cfg.peg_chamfer_width = 0.3e-3;
  cfg.through = true;
  const PartGeometry g = make_rect_peg_geometry(PartConfig{}, cfg);
  const Shape& tip = *find(g.plug, "tip");
  ASSERT_EQ(tip.vertices.size(), 8u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(std::abs(tip.vertices[k].x()), 6e-3 - 0.3e-3, kPegEps);
    EXPECT_NEAR(std::abs(tip.vertices[k].y()), 4e-3 - 0.3e-3, kPegEps);
    EXPECT_NEAR(std::abs(tip.vertices[4 + k].x()), 6e-3, kPegEps);
    EXPECT_NEAR(tip.vertices[4 + k].z(), 0.3e-3, kPegEps);
  }
  EXPECT_EQ(find(g.fixture, "base"), nullptr);
  EXPECT_EQ(count_prefix(g.fixture, "leg_"), 4);
  EXPECT_NEAR(lowest(g.fixture), -g.mating_face_height, kPegEps);
  for (int i = 0; i < 4; ++i) {  // legs out of the hole's column
    const Shape& leg = *find(g.fixture, "leg_" + std::to_string(i));
    EXPECT_GE(std::abs(leg.position.x()) - leg.half_size.x(), 6.025e-3 - kPegEps);
    EXPECT_GE(std::abs(leg.position.y()) - leg.half_size.y(), 4.025e-3 - kPegEps);
  }
}

TEST(RectPegFreePlay, ClearanceAcrossFacesMoreAcrossCorners) {
  const RectPegConfig cfg = rect_config(0.05e-3);
  EXPECT_NEAR(rect_peg_free_play(cfg, 0.0), 0.05e-3, 1e-15);
  EXPECT_NEAR(rect_peg_free_play(cfg, 0.5 * M_PI), 0.05e-3, 1e-15);
  EXPECT_NEAR(rect_peg_free_play(cfg, 0.25 * M_PI), 0.05e-3 * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(rect_peg_free_play(cfg, std::atan(0.5)), 0.05e-3 / std::cos(std::atan(0.5)), 1e-15);
}

// Clear errors.

void expect_refused(const std::function<void()>& make, const std::string& field) {
  try {
    make();
    ADD_FAILURE() << "accepted a config bad in " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(PegGeometryErrors, EachBadRoundFieldIsNamed) {
  const PartConfig part;
  auto bad = [&](auto change, const std::string& field, PartConfig p = PartConfig{}) {
    RoundPegConfig c;
    change(c);
    expect_refused([&] { make_round_peg_geometry(p, c); }, field);
  };
  bad([](RoundPegConfig& c) { c.diameter = 0; }, "round_peg.diameter");
  bad([](RoundPegConfig& c) { c.clearance = 0; }, "round_peg.clearance must be > 0");
  bad([](RoundPegConfig& c) { c.clearance = -0.01e-3; }, "round_peg.clearance");
  bad([](RoundPegConfig& c) { c.clearance = std::nan(""); }, "round_peg.clearance");
  // So fine that the polygon within a tenth of it would need 1120 faces (at most 720).
  bad([](RoundPegConfig& c) { c.clearance = 0.2e-6; },
      "round_peg.clearance (0.0002 mm) is too fine");
  bad([](RoundPegConfig& c) { c.depth = 0; }, "round_peg.depth");
  bad([](RoundPegConfig& c) { c.length = 11e-3; }, "round_peg.length");
  bad([](RoundPegConfig& c) { c.hole_chamfer_width = 1.2e-3; },
      "the chamfer would cut through the wall");
  bad([](RoundPegConfig& c) { c.hole_chamfer_width = -0.1e-3; }, "round_peg.hole_chamfer_width");
  bad([](RoundPegConfig& c) { c.hole_chamfer_angle = 0; }, "round_peg.hole_chamfer_angle");
  bad([](RoundPegConfig& c) { c.hole_chamfer_angle = 90 * kDegree; },
      "round_peg.hole_chamfer_angle");
  bad([](RoundPegConfig& c) { c.hole_chamfer_angle = 1 * kDegree; }, "no wall left below it");
  bad([](RoundPegConfig& c) { c.peg_chamfer_width = 5e-3; }, "round_peg.peg_chamfer_width");
  bad(
      [](RoundPegConfig& c) {
        c.peg_chamfer_width = 1e-3;
        c.peg_chamfer_angle = -1 * kDegree;
      },
      "round_peg.peg_chamfer_angle");
  bad(
      [](RoundPegConfig& c) {
        c.peg_chamfer_width = 1e-3;
        c.peg_chamfer_angle = 5 * kDegree;
      },
      "reach into the grip");
  PartConfig thin;
  thin.wall_thickness = 0;
  bad([](RoundPegConfig&) {}, "part.wall_thickness", thin);
  PartConfig no_base;
  no_base.base_thickness = 0;
  bad([](RoundPegConfig&) {}, "part.base_thickness", no_base);
  RoundPegConfig through;
  through.through = true;
  EXPECT_NO_THROW(make_round_peg_geometry(no_base, through)) << "a through hole has no base";
  EXPECT_NO_THROW(make_round_peg_geometry(part, RoundPegConfig{}));
}

TEST(PegGeometryErrors, EachBadRectFieldIsNamed) {
  auto bad = [&](auto change, const std::string& field) {
    RectPegConfig c;
    change(c);
    expect_refused([&] { make_rect_peg_geometry(PartConfig{}, c); }, field);
  };
  bad([](RectPegConfig& c) { c.width = 0; }, "rect_peg.width");
  bad([](RectPegConfig& c) { c.length = -1e-3; }, "rect_peg.length");
  bad([](RectPegConfig& c) { c.clearance = 0; }, "rect_peg.clearance");
  bad([](RectPegConfig& c) { c.depth = 0; }, "rect_peg.depth");
  bad([](RectPegConfig& c) { c.height = 10e-3; }, "rect_peg.height");
  bad([](RectPegConfig& c) { c.hole_chamfer_width = 1e-3; }, "cut through the wall");
  bad(
      [](RectPegConfig& c) {
        c.width = 2e-3;
        c.peg_chamfer_width = 1e-3;
      },
      "rect_peg.peg_chamfer_width");
  EXPECT_NO_THROW(make_rect_peg_geometry(PartConfig{}, RectPegConfig{}));
}

}  // namespace
}  // namespace smp::geometry
