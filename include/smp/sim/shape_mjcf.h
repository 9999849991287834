#pragma once
// MJCF text of a part's collision shapes (part_geometry.h): what the cell's model and a test's
// small model both write, so that they collide the same.
#include <string>

#include "smp/geometry/part_geometry.h"

namespace smp::sim {

// m, MuJoCo's mpr_tolerance: the depth error of its convex (MPR) collisions, the pegs' meshes and
// cylinder against the fixture's sectors. Its default (1e-6 m) is 2 % of a 0.05 mm clearance and
// under-reports a push into the corner of two sectors by 0.5 um; box-box and box-plane pairs (the
// D-sub) do not use it.
inline constexpr double kConvexCollisionTolerance = 1e-10;

struct GeomClass {
  int contype = 0;
  int conaffinity = 0;
};

// `<geom .../>` of one shape, named prefix + shape.name, at its position less `origin` (m, the
// owner's frame: the body's origin in it).
std::string mjcf_geom(const geometry::Shape& shape, const std::string& prefix, const Vec3& origin,
                      GeomClass collides);
// `<mesh .../>` for the <asset> section when the shape is a kConvexMesh (named prefix +
// shape.name, the geom's mesh), else "".
std::string mjcf_mesh_asset(const geometry::Shape& shape, const std::string& prefix);

}  // namespace smp::sim
