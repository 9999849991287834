#pragma once
// A round or rectangular peg and the block with its hole, as collision shapes (convex meshes for
// the block's sectors and a chamfered peg tip, boxes for the rest), in the frames of
// part_geometry.h. SI units.
//
// The round hole is a regular N-gon prism whose faces are tangent to the true hole circle
// (radius R = (diameter + clearance) / 2); face i's outward normal (away from the axis) is at
// angle 2 pi i / N from the fixture's x axis. N is the smallest count >= kMinRoundHoleWalls
// with R (1 / cos(pi / N) - 1) <= clearance / 10: the polygon's vertices stand at most a tenth
// of the clearance outside the circle. Behind each face the block is ONE convex mesh, sector_i,
// whose cross-section (radial, z) runs: the wall at R from the hole's depth up to the chamfer's
// depth; the chamfer's cone (hole chamfer only) up to the mating face at R + chamfer width; the
// mating face out to R + chamfer width + wall_thickness; the outside back down to the hole's
// depth. Along the face it spans the wedge between the radial planes through the polygon's
// vertices and reaches kRingOverlap past them into its neighbours (no gap at the seams, nothing
// in the hole). One mesh a face instead of three boxes (chamfer, rim, wall) makes a third of the
// geoms and twice the steps per second (peg_physics_test); box-box collision, which threw a box
// peg off a tilted box in MuJoCo 2.2, is not used against the hole.
// The rectangular hole is the same with 4 faces (sectors mitred at 45 deg at the corners).
//
// Blind hole: a base box under the floor (the floor is the base's top at z = -depth), on the
// table: mating_face_height = depth + base_thickness. Through hole: no floor; `depth` is the
// plate's thickness, seated = the tip flush with the plate's bottom face; the block stands on
// four legs (leg_i) under its walls, kThroughHoleLegHeight tall, so that a peg pushed past
// seated until its grip meets the mating face still ends kThroughHoleLegHeight - kPegGripGap
// above the table.
//
// The plug: the peg from its tip (z = 0) up to the grip, then the grip, a box kPegGripLip wider
// than the peg on each side, from kPegGripGap above the mating face when seated (z = depth +
// kPegGripGap) to the top (z = length for the round peg, height for the rect one). The grasp
// point is the centre of the part above the mating face when seated (z = (depth + top) / 2,
// inside the grip); the inertia box is that part's extent (grip width across, top - depth tall).
// A chamfer on the peg's tip makes its lowest (chamfer depth) a convex-mesh frustum, for the
// round peg a polygon inscribed in the true circle within a tenth of the clearance.
#include "smp/geometry/part_config.h"
#include "smp/geometry/part_geometry.h"

namespace smp::geometry {

inline constexpr int kMinRoundHoleWalls = 8;
// The most faces a round hole (or vertices a peg's tip ring) may take: a clearance so fine that
// a tenth of it needs more is refused (a 10 mm hole takes 112 at 0.02 mm, 720 at 0.5 um).
inline constexpr int kMaxRoundHoleWalls = 720;
inline constexpr double kPegGripGap = 1.0e-3;            // m, see above
inline constexpr double kPegGripLip = 1.0e-3;            // m, grip beyond the peg, each side
inline constexpr double kThroughHoleLegHeight = 3.0e-3;  // m, plate bottom above the table

// Faces of the round hole's polygon (see above): >= kMinRoundHoleWalls. Radius and clearance in
// m, both > 0.
int round_hole_wall_count(double hole_radius, double clearance);
// Vertices per ring of a chamfered round peg's tip frustum: the smallest M >= kMinRoundHoleWalls
// with radius (1 - cos(pi / M)) <= clearance / 10 (the inscribed polygon's faces dip at most
// that far inside the circle).
int round_peg_tip_vertex_count(double peg_radius, double clearance);

// Throw std::invalid_argument naming the field when the config makes no fitting pair.
PartGeometry make_round_peg_geometry(const PartConfig& part, const RoundPegConfig& peg);
PartGeometry make_rect_peg_geometry(const PartConfig& part, const RectPegConfig& peg);

// Free play of the upright peg in the built hole (the polygon, not the circle): the total
// lateral travel (m) of its axis along `direction` (rad from the fixture's x axis), from
// resting on the wall on one side to resting on the wall on the other. The axis moves in the
// hole's polygon shrunk by the peg's radius: a regular N-gon of apothem clearance / 2, so the
// travel is clearance across faces (direction 0, even N) and clearance / cos(pi / N) across
// vertices (direction pi / N, even N). Rect: a square of half side clearance / 2: clearance
// across faces, clearance sqrt(2) across the corners.
double round_peg_free_play(const RoundPegConfig& peg, double direction);
double rect_peg_free_play(const RectPegConfig& peg, double direction);

}  // namespace smp::geometry
