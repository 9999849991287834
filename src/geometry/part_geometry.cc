#include "smp/geometry/part_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace smp::geometry {

Shape Shape::box(std::string name, const Vec3& position, const Vec3& half_size,
                 const Quat& orientation) {
  Shape s;
  s.kind = Kind::kBox;
  s.name = std::move(name);
  s.position = position;
  s.orientation = orientation;
  s.half_size = half_size;
  return s;
}

Shape Shape::yawed_box(std::string name, const Vec3& position, double yaw, const Vec3& half_size) {
  return box(std::move(name), position, half_size, Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())));
}

Shape Shape::cylinder(std::string name, const Vec3& position, double radius, double half_length,
                      const Quat& orientation) {
  Shape s = box(std::move(name), position, Vec3(radius, radius, half_length), orientation);
  s.kind = Kind::kCylinder;
  return s;
}

Shape Shape::convex_mesh(std::string name, const Vec3& position, std::vector<Vec3> vertices) {
  Shape s;
  s.kind = Kind::kConvexMesh;
  s.name = std::move(name);
  s.position = position;
  s.vertices = std::move(vertices);
  return s;
}

double support(const Shape& s, const Vec3& direction) {
  const Vec3 u = s.orientation.conjugate() * direction;  // shape frame
  const Vec3& h = s.half_size;
  const double centre = s.position.dot(direction);
  const double across = std::hypot(u.x(), u.y());  // of u, normal to the shape's z
  switch (s.kind) {
    case Shape::Kind::kBox: return centre + h.cwiseProduct(u.cwiseAbs()).sum();
    case Shape::Kind::kCylinder: return centre + h.z() * std::abs(u.z()) + h.x() * across;
    case Shape::Kind::kSphere: return centre + h.x() * u.norm();
    case Shape::Kind::kCapsule: return centre + h.z() * std::abs(u.z()) + h.x() * u.norm();
    case Shape::Kind::kEllipsoid: return centre + h.cwiseProduct(u).norm();
    case Shape::Kind::kConvexMesh: {
      double most = -std::numeric_limits<double>::infinity();
      for (const Vec3& v : s.vertices) most = std::max(most, v.dot(u));
      return centre + most;
    }
  }
  return centre;
}

double support(const std::vector<Shape>& shapes, const Vec3& direction) {
  double most = -std::numeric_limits<double>::infinity();
  for (const Shape& s : shapes) most = std::max(most, support(s, direction));
  return most;
}

bool HoleOutline::contains(const Vec2& p) const noexcept {
  if (p.squaredNorm() > radius * radius) return false;
  for (std::size_t i = 0; i < normals.size(); ++i)
    if (normals[i].dot(p) > offsets[i]) return false;
  return true;
}

}  // namespace smp::geometry
