#include "smp/geometry/shape_outline.h"

#include <algorithm>
#include <cmath>

namespace smp::geometry {
namespace {

constexpr int kCylinderSides = 48;  // the drawn circle's polygon

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

}  // namespace

std::vector<Vec3> shape_points(const Shape& s, const Pose& place) {
  std::vector<Vec3> local;
  switch (s.kind) {
    case Shape::Kind::kBox:
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          for (int sz : {-1, 1})
            local.emplace_back(sx * s.half_size.x(), sy * s.half_size.y(), sz * s.half_size.z());
      break;
    case Shape::Kind::kCylinder:
      for (int i = 0; i < kCylinderSides; ++i) {
        const double a = 2.0 * kPi * i / kCylinderSides;
        for (int sz : {-1, 1})
          local.emplace_back(s.half_size.x() * std::cos(a), s.half_size.x() * std::sin(a),
                             sz * s.half_size.z());
      }
      break;
    case Shape::Kind::kConvexMesh: local = s.vertices; break;
    case Shape::Kind::kSphere:
    case Shape::Kind::kCapsule:
    case Shape::Kind::kEllipsoid:
      // Points on the surface by latitude and longitude (the capsule's hemispheres apart by its
      // length), close enough for a drawing.
      for (int i = 0; i <= kCylinderSides / 2; ++i) {
        const double lat = kPi * i / (kCylinderSides / 2) - 0.5 * kPi;
        const double lift =
            s.kind == Shape::Kind::kCapsule ? (lat < 0 ? -s.half_size.z() : s.half_size.z()) : 0.0;
        const Vec3 r = s.kind == Shape::Kind::kEllipsoid
                           ? s.half_size
                           : Vec3(s.half_size.x(), s.half_size.x(), s.half_size.x());
        for (int j = 0; j < kCylinderSides; ++j) {
          const double lon = 2.0 * kPi * j / kCylinderSides;
          local.emplace_back(r.x() * std::cos(lat) * std::cos(lon),
                             r.y() * std::cos(lat) * std::sin(lon), r.z() * std::sin(lat) + lift);
          if (lift != 0.0 && i == kCylinderSides / 4)  // the equator twice: the capsule's side
            local.emplace_back(local.back() - Vec3(0, 0, 2.0 * lift));
        }
      }
      break;
  }
  std::vector<Vec3> out;
  out.reserve(local.size());
  for (const Vec3& p : local) out.push_back(place * (s.position + s.orientation * p));
  return out;
}

Polygon convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  Polygon h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

Polygon top_outline(const Shape& s, const Pose& place) {
  std::vector<Vec2> xy;
  for (const Vec3& p : shape_points(s, place)) xy.emplace_back(p.x(), p.y());
  return convex_hull(std::move(xy));
}

Polygon section_at_y0(const Shape& s, const Pose& place) {
  // The section of a convex hull by a plane is the hull of where the segments between its
  // points cross it (the edges among them; the other segments cross inside).
  const std::vector<Vec3> p = shape_points(s, place);
  std::vector<Vec2> xz;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].y() == 0.0) xz.emplace_back(p[i].x(), p[i].z());
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if ((p[i].y() < 0.0) == (p[j].y() < 0.0) || p[i].y() == p[j].y()) continue;
      const double t = p[i].y() / (p[i].y() - p[j].y());
      const Vec3 q = p[i] + t * (p[j] - p[i]);
      xz.emplace_back(q.x(), q.z());
    }
  }
  return convex_hull(std::move(xz));
}

}  // namespace smp::geometry
