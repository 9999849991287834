#include "smp/sim/shape_mjcf.h"

#include <fmt/format.h>

#include <iterator>

namespace smp::sim {
namespace {

// fmt writes the shortest text that reads back to the same double.
std::string vec(const Vec3& v) { return fmt::format("{} {} {}", v.x(), v.y(), v.z()); }
std::string quat(const Quat& q) { return fmt::format("{} {} {} {}", q.w(), q.x(), q.y(), q.z()); }

}  // namespace

std::string mjcf_geom(const geometry::Shape& s, const std::string& prefix, const Vec3& origin,
                      GeomClass c) {
  const std::string where = fmt::format("name=\"{}{}\" pos=\"{}\" quat=\"{}\"", prefix, s.name,
                                        vec(s.position - origin), quat(s.orientation));
  const std::string collides =
      fmt::format("contype=\"{}\" conaffinity=\"{}\"", c.contype, c.conaffinity);
  switch (s.kind) {
    case geometry::Shape::Kind::kBox:
      return fmt::format("<geom type=\"box\" {} size=\"{}\" {}/>", where, vec(s.half_size),
                         collides);
    case geometry::Shape::Kind::kCylinder:
      return fmt::format("<geom type=\"cylinder\" {} size=\"{} {}\" {}/>", where, s.half_size.x(),
                         s.half_size.z(), collides);
    case geometry::Shape::Kind::kConvexMesh:
      return fmt::format("<geom type=\"mesh\" mesh=\"{}{}\" {} {}/>", prefix, s.name, where,
                         collides);
    case geometry::Shape::Kind::kSphere:
      return fmt::format("<geom type=\"sphere\" {} size=\"{}\" {}/>", where, s.half_size.x(),
                         collides);
    case geometry::Shape::Kind::kCapsule:
      return fmt::format("<geom type=\"capsule\" {} size=\"{} {}\" {}/>", where, s.half_size.x(),
                         s.half_size.z(), collides);
    case geometry::Shape::Kind::kEllipsoid:
      return fmt::format("<geom type=\"ellipsoid\" {} size=\"{}\" {}/>", where, vec(s.half_size),
                         collides);
  }
  return {};
}

std::string mjcf_mesh_asset(const geometry::Shape& s, const std::string& prefix) {
  if (s.kind != geometry::Shape::Kind::kConvexMesh) return {};
  std::string v;
  for (const Vec3& p : s.vertices) fmt::format_to(std::back_inserter(v), "{} ", vec(p));
  if (!v.empty()) v.pop_back();
  return fmt::format("<mesh name=\"{}{}\" vertex=\"{}\"/>", prefix, s.name, v);
}

}  // namespace smp::sim
