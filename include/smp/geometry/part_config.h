#pragma once
// The part in the gripper and the fixture it goes into, as a world file describes them: the
// `part:` section (what every kind has) and one section per kind (`dsub:`, `round_peg:`,
// `rect_peg:`, `mjcf:`), SI units. Frames: see part_geometry.h.
#include <cmath>
#include <string>

#include "smp/spatial/types.h"

namespace smp::geometry {

enum class PartKind {
  kDsub,      // a D-subminiature plug into its receptacle (section dsub:)
  kRoundPeg,  // a round peg into a round hole (section round_peg:)
  kRectPeg,   // a rectangular peg into a rectangular hole (section rect_peg:)
  kMjcf,      // the user's own plug and fixture, MuJoCo geoms in an MJCF file (section mjcf:)
};

// D-sub shell sizes, standard density: E (DE-9), A (DA-15), B (DB-25), C (DC-37), D (DD-50).
enum class DShell { kE, kA, kB, kC, kD };

struct PartConfig {
  PartKind kind = PartKind::kDsub;
  double mass = 0.03;     // kg, the part in the gripper
  double friction = 0.3;  // Coulomb coefficient of every contact
  // m, the fixture's wall thickness normal to each wall. 1 mm keeps a 0.5 m/s approach (0.125
  // mm per 0.25 ms step) from passing through a wall.
  double wall_thickness = 1.0e-3;
  double base_thickness = 2.0e-3;  // m, the fixture's base below a blind hole's floor
};

struct DsubConfig {
  DShell shell = DShell::kE;
  double clearance = 0.2e-3;  // m, total: cavity minus plug across each pair of walls
  double depth = 6.0e-3;      // m, cavity depth from the mating face to its floor
  // Pin engagement: the socket contacts' spring fingers rub on the pins over the last
  // pin_engagement_length of the stroke, a Coulomb friction of pin_force_per_contact per
  // contact opposing insertion and withdrawal (0 turns it off).
  double pin_force_per_contact = 0.5;     // N per contact (DE-9: 4.5 N in all, DB-25: 12.5 N)
  double pin_engagement_length = 3.0e-3;  // m, before the floor
  double pin_friction_stiffness = 2.0e4;  // N/m, pre-sliding stiffness of that friction
};

// Chamfers: width (m) measured across the face it cuts into, normal to the axis (0: none);
// angle (rad) from the axis of the hole. A 45-degree chamfer of width w is w deep too.
struct RoundPegConfig {
  double diameter = 10e-3;             // m, of the peg
  double clearance = 0.05e-3;          // m, total: hole diameter minus peg diameter
  double depth = 10e-3;                // m, of the hole, from the mating face
  double length = 20e-3;               // m, of the peg, from its tip to the grasp's far side
  double hole_chamfer_width = 0.5e-3;  // m, on the hole's edge
  double hole_chamfer_angle = 45.0 * kDegree;  // rad
  double peg_chamfer_width = 0.0;              // m, on the peg's tip
  double peg_chamfer_angle = 45.0 * kDegree;   // rad
  bool through = false;  // a through hole (the fixture stands on legs) or a blind one
};

struct RectPegConfig {
  double width = 10e-3;                // m, of the peg along the hole's x
  double length = 10e-3;               // m, of the peg along the hole's y
  double clearance = 0.05e-3;          // m, total, across each pair of walls
  double depth = 10e-3;                // m, of the hole, from the mating face
  double height = 20e-3;               // m, of the peg, from its tip to the grasp's far side
  double hole_chamfer_width = 0.5e-3;  // m, on the hole's edge
  double hole_chamfer_angle = 45.0 * kDegree;  // rad
  double peg_chamfer_width = 0.0;              // m, on the peg's tip
  double peg_chamfer_angle = 45.0 * kDegree;   // rad
  bool through = false;
};

// The user's own part (mjcf_part.h): two bodies of an MJCF file, each with a site that gives its
// frame. Tip site (on the plug): origin at the tool point, z along the plug away from its tip.
// Mating site (on the fixture): origin at the hole's mouth, z out of the hole. Seated: the tip
// site `depth` below the mating site, the two z axes aligned.
struct MjcfPartConfig {
  std::string file;                // the MJCF file; a relative path is from the world file's folder
  std::string fixture_file;        // the fixture's MJCF file, if not the same file
  std::string plug_body = "plug";  // the plug: this body and the bodies below it
  std::string fixture_body = "fixture";  // the fixture: this body and the bodies below it
  std::string tip_site = "tip";          // on the plug (or a body below it)
  std::string mating_site = "mating";    // on the fixture
  std::string grasp_site;    // where the jaws' centre is, on the plug; "": its centre of mass
  double depth = 0.0;        // m, of the seated tip site below the mating site (required)
  double hole_radius = 0.0;  // m, ground truth counts a depth within this of the hole's axis
};

}  // namespace smp::geometry
