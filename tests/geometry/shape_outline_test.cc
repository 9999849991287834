// Outlines of shapes for drawings: against the shapes' closed forms.
#include "smp/geometry/shape_outline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace smp::geometry {
namespace {

double area(const Polygon& p) {  // shoelace, > 0 counter-clockwise
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

TEST(ShapeOutline, ABoxSeenFromAboveAndCutThroughIsItsRectangles) {
  const Shape b = Shape::box("b", Vec3(1.0, 0.0, 2.0), Vec3(0.5, 0.25, 1.0));
  const Polygon top = top_outline(b, Pose());
  ASSERT_EQ(top.size(), 4u);
  EXPECT_NEAR(area(top), 1.0 * 0.5, 1e-12);
  const Polygon cut = section_at_y0(b, Pose());
  ASSERT_EQ(cut.size(), 4u);
  EXPECT_NEAR(area(cut), 1.0 * 2.0, 1e-12);
  for (const Vec2& p : cut) {
    EXPECT_NEAR(std::abs(p.x() - 1.0), 0.5, 1e-12);
    EXPECT_NEAR(std::abs(p.y() - 2.0), 1.0, 1e-12);
  }
}

TEST(ShapeOutline, APlaneThatMissesAShapeCutsNothing) {
  const Shape b = Shape::box("b", Vec3(0.0, 2.0, 0.0), Vec3(0.5, 0.5, 0.5));
  EXPECT_TRUE(section_at_y0(b, Pose()).empty());
  // ... until the shape is placed across it.
  EXPECT_EQ(section_at_y0(b, Pose(Vec3(0.0, -2.0, 0.0), Quat::Identity())).size(), 4u);
}

TEST(ShapeOutline, ATurnedBoxFromAboveIsTurnedAndACylinderIsACircle) {
  const Shape b = Shape::yawed_box("b", Vec3::Zero(), std::atan(1.0), Vec3(1.0, 1.0, 1.0));
  const Polygon top = top_outline(b, Pose());
  EXPECT_NEAR(area(top), 4.0, 1e-12);  // a square turned by 45 degrees: the same area
  double reach = 0.0;
  for (const Vec2& p : top) reach = std::max(reach, std::abs(p.x()));
  EXPECT_NEAR(reach, std::sqrt(2.0), 1e-12);

  const Shape c = Shape::cylinder("c", Vec3::Zero(), 0.005, 0.01);
  const double n = 48, r = 0.005;  // the drawn polygon, inscribed
  EXPECT_NEAR(area(top_outline(c, Pose())), 0.5 * n * r * r * std::sin(2 * M_PI / n), 1e-15);
  EXPECT_NEAR(area(section_at_y0(c, Pose())), 2 * r * 0.02, 1e-12);
}

TEST(ShapeOutline, TheHullKeepsTheCornersOnly) {
  const Polygon h = convex_hull(
      {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0.5, 0.5), Vec2(0.5, 0), Vec2(1, 1)});
  EXPECT_EQ(h.size(), 4u);
  EXPECT_NEAR(area(h), 1.0, 1e-15);
}

}  // namespace
}  // namespace smp::geometry
