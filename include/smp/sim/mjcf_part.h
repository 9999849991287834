#pragma once
// The user's own part (part.kind: mjcf): the plug and the fixture read from an MJCF file (or
// two), as MuJoCo compiles them, into the PartGeometry every part kind has. The cell then builds
// its grasp, sensor and servo around it as for the built-in parts, and ground truth is the same.
//
// Read from the file: the collision geoms (box, sphere, capsule, cylinder, ellipsoid, mesh: its
// convex hull) of the plug body and the bodies below it, in the tip site's frame, and of the
// fixture body and those below it, in the mating site's frame, at the file's reference pose
// (qpos0). A geom that collides with nothing in the file (contype and conaffinity 0) is
// visual and left out. Not read: masses (part.mass), friction and contact parameters (part.friction
// and physics:, as for every part), joints of the plug or fixture body itself (the cell holds the
// plug and fixes the fixture). The fixture stands on the table by its lowest point.
#include <cstddef>

#include "smp/geometry/part_config.h"
#include "smp/geometry/part_geometry.h"

namespace smp::sim {

// The most bytes an MJCF file of a part may have, with its includes (its meshes are files of
// their own: each at most kMaxMjcfAssetBytes).
inline constexpr unsigned long kMaxMjcfPartBytes = 16ul << 20;
inline constexpr unsigned long kMaxMjcfAssetBytes = 64ul << 20;  // a binary STL of ~1.3 M faces
// What a part may hold, counted before MuJoCo compiles it (geoms, in the text) and after (meshes
// and their vertices). The largest shipped part, the round peg's hole, has 112 geoms and
// compiles in about 4 ms; 20,000 geoms took MuJoCo 2 s to load, 100,000 more than 60 s. Each
// contact of the part costs the cell's step (docs/parts.md: what a part can afford).
inline constexpr std::size_t kMaxPartGeoms = 2000;
inline constexpr int kMaxPartMeshes = 200;
inline constexpr int kMaxPartMeshVertices = 200'000;
// What one element may ask MuJoCo to allocate by its numbers, not its text: the texels of a
// texture (a 2048 x 2048 one), the samples of a height field, a <numeric>'s size, each of
// <size>'s counts (nstack: 32 MiB of mjtNum).
inline constexpr unsigned long kMaxMjcfSamples = 1ul << 22;

// Throws std::invalid_argument whose message begins with the field at fault ("mjcf.tip_site:
// parts/hex.xml has no site named 'tipp' (did you mean 'tip'?)"): a file that cannot be read or
// is not an MJCF model, a body or site that is not there or not where it must be, a plug or
// fixture with no collision geom, a plane or height field, a joint inside the plug or fixture.
geometry::PartGeometry make_mjcf_part_geometry(const geometry::MjcfPartConfig& mjcf);

}  // namespace smp::sim
