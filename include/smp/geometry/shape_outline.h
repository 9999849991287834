#pragma once
// Outlines of a part's shapes for drawings (docs/parts.md): each shape, placed by a pose, seen
// from above (its projection on the xy-plane) and cut by the xz-plane (its section at y = 0).
// Both are convex polygons, counter-clockwise, m. Setup and reporting only.
#include <vector>

#include "smp/geometry/part_geometry.h"
#include "smp/spatial/pose.h"

namespace smp::geometry {

using Polygon = std::vector<Vec2>;

// The shape's corners (a box's 8, a mesh's vertices, a cylinder's two 48-gons), through `place`.
std::vector<Vec3> shape_points(const Shape& s, const Pose& place);
// Seen from above: the convex hull of its points' (x, y).
Polygon top_outline(const Shape& s, const Pose& place);
// Cut by the plane y = 0: its (x, z) section; empty if the plane misses it.
Polygon section_at_y0(const Shape& s, const Pose& place);
// The convex hull of points (Andrew's monotone chain), counter-clockwise, no repeated point.
Polygon convex_hull(std::vector<Vec2> points);

}  // namespace smp::geometry
