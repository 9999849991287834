#pragma once
// D-subminiature plug and receptacle as convex boxes, from the shells' dimension tables.
//
// Names. In the cell the plug is the part in the gripper, which enters, and the receptacle is
// fixed on the table. Mechanically the entering part is the socket-contact (female) connector,
// whose D-shell fits inside the pin-contact (male) connector's shell; connector makers call the
// pin side the "plug". Here the plug's D is the socket shell's outside, and the receptacle's
// cavity is that D grown by half the clearance normal to each of its four sides.
//
// The D (mating-face view, xy-plane): a trapezoid with its two long sides along x, the wide one
// at +y, and flanks leaning 10 degrees outward from the y axis. Plug frame: origin at the centre
// of the D's tip face (the tool point), z up along the part. Receptacle frame: origin at the
// centre of the mating face (the top of the walls), z up, the cavity below it.
#include <array>

#include "smp/geometry/part_config.h"
#include "smp/geometry/part_geometry.h"

namespace smp::geometry {

// One shell's D, outside, from its dimension table.
struct DShellSize {
  double wide_width = 0.0;  // m, across the D along its wide long side
  double height = 0.0;      // m, between the two long sides
};

// Dimension table of one shell, mm as published, stored in m. Sources: KiCad's footprint
// generator (kicad-footprint-generator, the D-sub script's sizes_table: connwidth 16.3 / 24.6 /
// 38.3 / 54.8 mm, connheight_female 7.9 mm, connheight_male 8.3 mm, side_angle_degree = 10,
// shells E to C) and KiCad's 3D model generator (kicad-3d-models-in-freecad,
// Connector_Dsub/cq_dsub.py, get_dsub_size: shell width "A" female 16.30 / 38.30 / 54.80 mm,
// male 16.92 / 38.96 / 55.42 mm, after the Power Dynamics D-sub catalogue, section 7); the A
// shell's male width 25.25 mm and the flanges 30.81 / 39.14 / 53.04 x 12.55 mm as in NopSCADlib's
// d_connectors.scad, the C shell's flange 69.32 mm and the D shell's 66.93 x 15.37 mm after ITT
// Cannon's engaging-face drawing (MIL-DTL-24308 shells 1 to 5). Neither KiCad source has the D
// shell (DD-50, three rows): its pin (male) shell is the panel cutout for it (55.63 x 13.97 mm,
// the same cutout reference that gives 19.74 / 28.07 / 41.78 / 58.24 x 11.18 mm for E to C)
// less the 2.82 x 2.88 mm by which every other shell's cutout exceeds its male shell: 52.81 x
// 11.09 mm; its socket shell is that less 0.64 x 0.40 mm, as the others' (0.62 to 0.66 x 0.40).
struct DConnectorTable {
  DShell shell;
  const char* name;         // "DE-9"
  char shell_size;          // 'E'
  int contacts;             // 9
  DShellSize socket_shell;  // socket-contact (female) shell, outside: the plug's D
  DShellSize pin_shell;     // pin-contact (male) shell, outside: bounds the receptacle's cavity
  double flange_width;      // m, mounting flange along the long axis
  double flange_height;     // m, mounting flange across it
};
const DConnectorTable& connector_table(DShell shell) noexcept;

inline constexpr double kFlankAngle = 10.0 * 3.14159265358979323846 / 180.0;  // rad

// A convex D outline as four half-planes n . p <= offset (n: outward unit normal), in the order
// wide side (+y), narrow side (-y), +x flank, -x flank.
struct DOutline {
  std::array<Vec2, 4> normal;
  std::array<double, 4> offset;  // m

  // The D with the given wide width and height (m), flanks at kFlankAngle.
  static DOutline from_size(double wide_width, double height);
  DOutline grown(double distance) const;  // every side moved outward by distance (m)
  double height() const { return offset[0] + offset[1]; }  // m
  double half_width_at(double y) const;                    // m, x of the +x flank at height y
  double wide_width() const { return 2.0 * half_width_at(offset[0]); }     // m
  double narrow_width() const { return 2.0 * half_width_at(-offset[1]); }  // m
  // m, signed distance of p inside side i (>= 0: on the inner side)
  double inside(int i, const Vec2& p) const { return offset[i] - normal[i].dot(p); }
};

// A box: centre and half sizes (m), turned by yaw (rad) about the owning frame's z axis.
struct Box {
  Vec3 center = Vec3::Zero();
  double yaw = 0.0;
  Vec3 half_size = Vec3::Zero();

  std::array<Vec3, 8> corners() const;
};

struct ConnectorGeometry {
  const DConnectorTable* table = nullptr;
  double clearance = 0.0;       // m, total
  double depth = 0.0;           // m, cavity depth below the mating face
  double d_length = 0.0;        // m, the plug's D along z (1 mm longer than the depth)
  DOutline plug;                // the plug's D
  DOutline cavity;              // the receptacle's cavity: plug grown by clearance / 2
  DOutline receptacle_outside;  // cavity grown by the wall thickness
  // Plug frame. The D: a centre box and two boxes under the flanks, turned by -/+10 degrees.
  // Those leave the D's two wide-side corners cut by a chamfer of about 1.6 mm along the wide
  // side (real shells have ~1.6 mm corner radii there). The flank boxes stop flank_lead_in
  // short of the tip: a lead-in at the tip's flank corners, as real shells have, which also
  // keeps a flat-bottomed press to the centre box's 4 contacts instead of 12 (half the cost of
  // a physics step sliding on a wall's top).
  std::array<Box, 3> plug_d;
  double flank_lead_in = 0.0;  // m
  Box housing;  // the connector body above the D (flange size, 15 mm tall); the grasp is on it
  // Receptacle frame: wide wall (+y), narrow wall (-y), +x flank wall, -x flank wall.
  std::array<Box, 4> walls;
  Box base;  // the cavity's floor, the flange footprint, on the table

  Vec3 grasp_point() const { return housing.center; }  // m, plug frame: the jaws' centre
};

// Throws std::invalid_argument if the config makes no fitting pair.
ConnectorGeometry make_connector_geometry(const PartConfig& part, const DsubConfig& c);
// The same as the cell's part: the D boxes and housing, the walls and base, the cavity's outline.
PartGeometry make_dsub_geometry(const PartConfig& part, const DsubConfig& c);

}  // namespace smp::geometry
