#pragma once
// The geometry of any part and its fixture, as the cell builds it: the plug's and the fixture's
// collision shapes, where the gripper holds the plug, how deep it goes when seated, and the
// outline of the hole's opening (for ground truth). One definition for every part kind: the
// D-sub's comes from connector_geometry.h, the pegs' from peg_geometry.h.
//
// Plug frame: origin at the centre of the part's tip face (the tool point), z up along the part.
// Fixture frame: origin at the centre of the hole's mating face (the top of its walls), z up, the
// hole below. Seated: the tip at `depth` below the mating face.
#include <limits>
#include <string>
#include <vector>

#include "smp/spatial/types.h"

namespace smp::geometry {

using Vec2 = Eigen::Vector2d;

// One collision geom of the plug or the fixture, in its owner's frame.
struct Shape {
  enum class Kind {
    kBox,         // half_size: half sizes along the shape's own x, y, z
    kCylinder,    // about the shape's own z: half_size.x() radius, half_size.z() half length
    kConvexMesh,  // the convex hull of `vertices` (shape frame)
    kSphere,      // half_size.x() radius
    kCapsule,     // about the shape's own z: half_size.x() radius, half_size.z() half length
    kEllipsoid,   // half_size: the semi-axes along the shape's own x, y, z
  };
  Kind kind = Kind::kBox;
  std::string name;                     // unique within its owner ("wall_17")
  Vec3 position = Vec3::Zero();         // m, owner frame
  Quat orientation = Quat::Identity();  // owner frame
  Vec3 half_size = Vec3::Zero();        // m
  std::vector<Vec3> vertices;           // m, kConvexMesh only

  static Shape box(std::string name, const Vec3& position, const Vec3& half_size,
                   const Quat& orientation = Quat::Identity());
  static Shape yawed_box(std::string name, const Vec3& position, double yaw,
                         const Vec3& half_size);  // turned by yaw (rad) about the owner's z
  static Shape cylinder(std::string name, const Vec3& position, double radius, double half_length,
                        const Quat& orientation = Quat::Identity());
  static Shape convex_mesh(std::string name, const Vec3& position, std::vector<Vec3> vertices);
};

// m, owner frame: how far the shape reaches along the unit vector `direction` (owner frame),
// max over its points p of direction . p (the support function of a convex shape).
double support(const Shape& shape, const Vec3& direction);
// m: the same over several shapes (-inf for none).
double support(const std::vector<Shape>& shapes, const Vec3& direction);

// The hole's opening in the fixture's xy-plane: a convex polygon (n . p <= offset for every
// side, n the outward unit normal) within a circle of `radius` about the origin. Ground truth
// counts a depth only while the plug's tip centre is inside it.
struct HoleOutline {
  std::vector<Vec2> normals;
  std::vector<double> offsets;                              // m
  double radius = std::numeric_limits<double>::infinity();  // m

  bool contains(const Vec2& p) const noexcept;
};

struct PartGeometry {
  std::string name;                 // for reports: "DE-9", "round peg 10 mm, clearance 0.05 mm"
  std::vector<Shape> plug;          // plug frame
  std::vector<Shape> fixture;       // fixture frame
  Vec3 grasp_point = Vec3::Zero();  // m, plug frame: the jaws' centre, the plug's centre of mass
  Vec3 inertia_box = Vec3::Zero();  // m, full sizes of the solid box the plug's inertia is of
  double depth = 0.0;               // m, the tip's depth below the mating face when seated
  double mating_face_height = 0.0;  // m, of the mating face above the table
  HoleOutline outline;
  // m, how far the part may slide in the jaws (a compliant grasp's slip) before it has left
  // them: half the length the jaws hold.
  double grip_reach = 0.0;
  int contacts = 0;  // electrical contacts whose friction acts over the last stroke (0: none)
};

}  // namespace smp::geometry
