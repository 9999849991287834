#include "smp/geometry/peg_geometry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace smp::geometry {
namespace {

constexpr double kRingOverlap = 0.1e-3;  // m, each sector reaches this far past its face's ends

// One face of the hole's polygon, in the fixture's xy-plane.
struct Face {
  std::string suffix;       // of its sector's name: "3", "px"
  double yaw = 0.0;         // rad, of its outward normal (away from the axis) from the x axis
  double apothem = 0.0;     // m, of the hole's face from the axis
  double half_side = 0.0;   // m, half the face's side on the hole polygon
  double side_slope = 0.0;  // growth of half_side per m outward (tan(pi / N); 1 for a rectangle)
};

// m, half length along the face of its sector at `offset` (m) out from the hole's face.
double reach(const Face& f, double offset) {
  return f.half_side + f.side_slope * offset + kRingOverlap;
}

// Point (m) at `radial` out from the axis along the face's normal, `z` up, in the fixture frame.
Vec3 at(const Face& f, double radial, double z) {
  return Vec3(radial * std::cos(f.yaw), radial * std::sin(f.yaw), z);
}

// The block around a polygonal hole: per face a sector; see peg_geometry.h.
struct Hole {
  double depth = 0.0;          // m
  double wall = 0.0;           // m, thickness
  double chamfer_width = 0.0;  // m, 0: none
  double chamfer_angle = 0.0;  // rad from the axis
};

double chamfer_depth(double width, double angle) {
  return width > 0.0 ? width / std::tan(angle) : 0.0;
}

// Per face one convex mesh, the sector of the block behind it: its cross-section (radial, z)
// is the wall from the hole's depth up to the chamfer, the chamfer's cone up to the mating face
// at apothem + chamfer width, the mating face out to the block's outer apothem (apothem + width
// + wall thickness) and back down to the hole's depth; along the face it reaches its ends
// (half_side + side_slope * offset) and kRingOverlap past them into its neighbours.
void add_ring(std::vector<Shape>& out, const std::vector<Face>& faces, const Hole& h) {
  const double w = h.chamfer_width, hc = chamfer_depth(w, h.chamfer_angle);
  const double outer = w + h.wall;  // m, of the outer face beyond the hole's face
  // (offset from the hole's face outward, z) of the cross-section's corners
  std::vector<std::pair<double, double>> section{{0.0, -h.depth}, {outer, -h.depth}, {outer, 0.0}};
  if (w > 0.0) section.push_back({w, 0.0});
  section.push_back({0.0, -hc});
  for (const Face& f : faces) {
    const Vec3 normal(std::cos(f.yaw), std::sin(f.yaw), 0.0), along(-normal.y(), normal.x(), 0.0);
    const Vec3 centre = at(f, f.apothem + 0.5 * outer, -0.5 * h.depth);
    std::vector<Vec3> v;
    for (const auto& [offset, z] : section)
      for (int side : {-1, 1})
        v.push_back(at(f, f.apothem + offset, z) + side * reach(f, offset) * along - centre);
    out.push_back(Shape::convex_mesh("sector_" + f.suffix, centre, std::move(v)));
  }
}

// Under the block: a blind hole's base (its top the floor), or a through hole's four legs at
// `legs` (xy, m; under the walls). Returns the mating face's height above the table (m).
double add_support(std::vector<Shape>& out, const Hole& h, bool through, double base_thickness,
                   const Vec2& base_half, const std::vector<Vec2>& legs, double leg_yaw0) {
  if (!through) {
    out.push_back(Shape::box("base", Vec3(0, 0, -h.depth - 0.5 * base_thickness),
                             Vec3(base_half.x(), base_half.y(), 0.5 * base_thickness)));
    return h.depth + base_thickness;
  }
  const double half = 0.25 * h.wall, half_z = 0.5 * kThroughHoleLegHeight;
  for (std::size_t i = 0; i < legs.size(); ++i)
    out.push_back(Shape::yawed_box(
        fmt::format("leg_{}", i), Vec3(legs[i].x(), legs[i].y(), -h.depth - half_z),
        leg_yaw0 + 0.5 * kPi * static_cast<double>(i), Vec3(half, half, half_z)));
  return h.depth + kThroughHoleLegHeight;
}

// Departure (m) of a regular N-gon of apothem r from its circle, outside (circumscribed) or
// inside (inscribed, r the circumradius).
double outside_departure(double r, int n) { return r * (1.0 / std::cos(kPi / n) - 1.0); }
double inside_departure(double r, int n) { return r * (1.0 - std::cos(kPi / n)); }

// Smallest n >= kMinRoundHoleWalls with departure(r, n) <= bound, from the closed-form guess.
template <typename Departure>
int smallest_count(double guess, double r, double bound, Departure departure) {
  if (!(guess <= kMaxRoundHoleWalls))  // also NaN
    throw std::invalid_argument(
        fmt::format("a polygon within {} m of a {} m circle needs more than {} sides", bound, r,
                    kMaxRoundHoleWalls));
  int n = std::max(kMinRoundHoleWalls, static_cast<int>(std::ceil(guess)));
  while (departure(r, n) > bound) ++n;
  while (n > kMinRoundHoleWalls && departure(r, n - 1) <= bound) --n;
  return n;
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

// A chamfer `which` ("hole", "peg") of `width` (m) and `angle` (rad): the width >= 0 and, when
// there is one, the angle within (0, 90) deg and the width less than `limit` (m), said as
// `limit_text` ("part.wall_thickness (0.001 m): ...").
void check_chamfer(const char* section, const char* which, double width, double angle,
                   const std::string& limit_text, double limit) {
  require(width >= 0.0,
          fmt::format("{}.{}_chamfer_width must be >= 0 m (got {} m)", section, which, width));
  if (!(width > 0.0)) return;
  require(angle > 0.0 && angle < 0.5 * kPi,
          fmt::format("{}.{}_chamfer_angle must be between 0 and 90 degrees (got {} deg)", section,
                      which, angle / kDegree));
  require(width < limit, fmt::format("{}.{}_chamfer_width ({} m) must be less than {}", section,
                                     which, width, limit_text));
}

// Checks what every kind has; `section` names the kind's section ("round_peg").
void check_common(const PartConfig& part, const char* section, double clearance, double depth,
                  double top, const char* top_name, bool through, double hole_chamfer_width,
                  double hole_chamfer_angle, double peg_chamfer_width, double peg_chamfer_angle,
                  double peg_half_size, const char* peg_half_name) {
  require(clearance > 0.0,
          fmt::format("{}.clearance must be > 0 m (got {} m)", section, clearance));
  require(depth > 0.0, fmt::format("{}.depth must be > 0 m (got {} m)", section, depth));
  require(part.wall_thickness > 0.0,
          fmt::format("part.wall_thickness must be > 0 m (got {} m)", part.wall_thickness));
  require(through || part.base_thickness > 0.0,
          fmt::format("part.base_thickness must be > 0 m for a blind hole (got {} m)",
                      part.base_thickness));
  require(top > depth + 2.0 * kPegGripGap,
          fmt::format("{}.{} ({} m) must be more than depth + {} m ({} m): the peg needs a grip "
                      "above the mating face when seated",
                      section, top_name, top, 2.0 * kPegGripGap, depth + 2.0 * kPegGripGap));
  check_chamfer(section, "hole", hole_chamfer_width, hole_chamfer_angle,
                fmt::format("part.wall_thickness ({} m): the chamfer would cut through the wall",
                            part.wall_thickness),
                part.wall_thickness);
  if (hole_chamfer_width > 0.0) {
    const double hc = chamfer_depth(hole_chamfer_width, hole_chamfer_angle);
    require(hc < depth, fmt::format("{}.hole_chamfer_width and hole_chamfer_angle make a chamfer "
                                    "{} m deep, not less than depth ({} m): no wall left below it",
                                    section, hc, depth));
  }
  check_chamfer(section, "peg", peg_chamfer_width, peg_chamfer_angle,
                fmt::format("the peg's {} ({} m)", peg_half_name, peg_half_size), peg_half_size);
  if (peg_chamfer_width > 0.0) {
    const double hp = chamfer_depth(peg_chamfer_width, peg_chamfer_angle);
    require(hp < depth + kPegGripGap,
            fmt::format("{}.peg_chamfer_width and peg_chamfer_angle make a tip chamfer {} m long, "
                        "not less than depth + {} m ({} m): it would reach into the grip",
                        section, hp, kPegGripGap, depth + kPegGripGap));
  }
}

// The plug's grip (xy half sizes grip_half, m), grasp point and inertia box: see peg_geometry.h.
void add_grip(PartGeometry& g, double depth, double top, const Vec2& grip_half) {
  const double bottom = depth + kPegGripGap;
  g.plug.push_back(Shape::box("grip", Vec3(0, 0, 0.5 * (bottom + top)),
                              Vec3(grip_half.x(), grip_half.y(), 0.5 * (top - bottom))));
  g.grasp_point = Vec3(0, 0, 0.5 * (depth + top));
  g.inertia_box = Vec3(2.0 * grip_half.x(), 2.0 * grip_half.y(), top - depth);
  g.grip_reach = 0.5 * (top - bottom);  // the jaws hold the grip's full length
}

// Text of a length (m) in mm for names: "10", "0.05".
std::string mm(double m) { return fmt::format("{:.4g}", m * 1e3); }

}  // namespace

int round_hole_wall_count(double hole_radius, double clearance) {
  require(hole_radius > 0.0 && clearance > 0.0,
          "round_hole_wall_count: hole radius and clearance must be > 0 m");
  const double bound = 0.1 * clearance;
  // R (1 / cos(pi / N) - 1) <= bound  <=>  N >= pi / acos(R / (R + bound))
  return smallest_count(kPi / std::acos(hole_radius / (hole_radius + bound)), hole_radius, bound,
                        outside_departure);
}

int round_peg_tip_vertex_count(double peg_radius, double clearance) {
  require(peg_radius > 0.0 && clearance > 0.0,
          "round_peg_tip_vertex_count: peg radius and clearance must be > 0 m");
  const double bound = 0.1 * clearance;
  // r (1 - cos(pi / M)) <= bound  <=>  M >= pi / acos(1 - bound / r)
  return smallest_count(kPi / std::acos(std::max(-1.0, 1.0 - bound / peg_radius)), peg_radius,
                        bound, inside_departure);
}

PartGeometry make_round_peg_geometry(const PartConfig& part, const RoundPegConfig& c) {
  require(c.diameter > 0.0, fmt::format("round_peg.diameter must be > 0 m (got {} m)", c.diameter));
  const double r = 0.5 * c.diameter;
  check_common(part, "round_peg", c.clearance, c.depth, c.length, "length", c.through,
               c.hole_chamfer_width, c.hole_chamfer_angle, c.peg_chamfer_width, c.peg_chamfer_angle,
               r, "radius");
  const double R = r + 0.5 * c.clearance;
  const double faces_needed = kPi / std::acos(R / (R + 0.1 * c.clearance));  // see below
  require(faces_needed <= kMaxRoundHoleWalls,
          fmt::format("round_peg.clearance ({} mm) is too fine for a {} mm hole: its wall would "
                      "need {:.0f} faces to stay within a tenth of the clearance of the circle "
                      "(at most {})",
                      mm(c.clearance), mm(2.0 * R), faces_needed, kMaxRoundHoleWalls));
  const int n = round_hole_wall_count(R, c.clearance);
  const Hole hole{c.depth, part.wall_thickness, c.hole_chamfer_width, c.hole_chamfer_angle};

  PartGeometry g;
  g.name = fmt::format("round peg {} mm, clearance {} mm", mm(c.diameter), mm(c.clearance));
  g.depth = c.depth;
  std::vector<Face> faces;
  const double tan_half = std::tan(kPi / n);
  for (int i = 0; i < n; ++i)
    faces.push_back({std::to_string(i), 2.0 * kPi * i / n, R, R * tan_half, tan_half});
  add_ring(g.fixture, faces, hole);
  const double outer = R + hole.chamfer_width + hole.wall;  // m, the block's outer apothem
  std::vector<Vec2> legs;
  const double leg_radius = R + 0.75 * hole.wall;  // under the wall band, clear of the hole
  for (int i = 0; i < 4; ++i) {
    const double a = 0.25 * kPi + 0.5 * kPi * i;
    legs.emplace_back(leg_radius * std::cos(a), leg_radius * std::sin(a));
  }
  g.mating_face_height = add_support(g.fixture, hole, c.through, part.base_thickness,
                                     Vec2(outer + hole.wall, outer + hole.wall), legs, 0.25 * kPi);
  g.outline.radius = R;

  const double hp = chamfer_depth(c.peg_chamfer_width, c.peg_chamfer_angle);
  if (hp > 0.0) {
    const int m = round_peg_tip_vertex_count(r, c.clearance);
    std::vector<Vec3> v;
    for (const auto& [radius, z] : {std::pair{r - c.peg_chamfer_width, 0.0}, std::pair{r, hp}})
      for (int k = 0; k < m; ++k) {
        const double a = 2.0 * kPi * k / m;
        v.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
      }
    g.plug.push_back(Shape::convex_mesh("tip", Vec3::Zero(), std::move(v)));
  }
  const double body_top = c.depth + kPegGripGap;
  g.plug.push_back(
      Shape::cylinder("peg", Vec3(0, 0, 0.5 * (hp + body_top)), r, 0.5 * (body_top - hp)));
  add_grip(g, c.depth, c.length, Vec2(r + kPegGripLip, r + kPegGripLip));
  return g;
}

PartGeometry make_rect_peg_geometry(const PartConfig& part, const RectPegConfig& c) {
  require(c.width > 0.0, fmt::format("rect_peg.width must be > 0 m (got {} m)", c.width));
  require(c.length > 0.0, fmt::format("rect_peg.length must be > 0 m (got {} m)", c.length));
  const Vec2 half(0.5 * c.width, 0.5 * c.length);
  check_common(part, "rect_peg", c.clearance, c.depth, c.height, "height", c.through,
               c.hole_chamfer_width, c.hole_chamfer_angle, c.peg_chamfer_width, c.peg_chamfer_angle,
               half.minCoeff(), "half width or half length");
  const Vec2 hole_half = half + Vec2::Constant(0.5 * c.clearance);
  const Hole hole{c.depth, part.wall_thickness, c.hole_chamfer_width, c.hole_chamfer_angle};

  PartGeometry g;
  g.name = fmt::format("rect peg {} x {} mm, clearance {} mm", mm(c.width), mm(c.length),
                       mm(c.clearance));
  g.depth = c.depth;
  const double A = hole_half.x(), B = hole_half.y();
  const std::vector<Face> faces{{"px", 0.0, A, B, 1.0},
                                {"py", 0.5 * kPi, B, A, 1.0},
                                {"nx", kPi, A, B, 1.0},
                                {"ny", 1.5 * kPi, B, A, 1.0}};
  add_ring(g.fixture, faces, hole);
  const double grow = hole.chamfer_width + 2.0 * hole.wall;  // m, base beyond the hole
  std::vector<Vec2> legs;
  const double leg = 0.5 * hole.wall;  // the legs in the walls' corners, clear of the hole
  for (const Vec2& s : {Vec2(1, 1), Vec2(-1, 1), Vec2(-1, -1), Vec2(1, -1)})
    legs.push_back(s.cwiseProduct(Vec2(A + leg, B + leg)));
  g.mating_face_height = add_support(g.fixture, hole, c.through, part.base_thickness,
                                     hole_half + Vec2::Constant(grow), legs, 0.0);
  g.outline.normals = {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)};
  g.outline.offsets = {A, B, A, B};

  const double hp = chamfer_depth(c.peg_chamfer_width, c.peg_chamfer_angle);
  if (hp > 0.0) {
    std::vector<Vec3> v;
    for (const auto& [h, z] :
         {std::pair{Vec2(half - Vec2::Constant(c.peg_chamfer_width)), 0.0}, std::pair{half, hp}})
      for (const Vec2& s : {Vec2(1, 1), Vec2(-1, 1), Vec2(-1, -1), Vec2(1, -1)})
        v.emplace_back(s.x() * h.x(), s.y() * h.y(), z);
    g.plug.push_back(Shape::convex_mesh("tip", Vec3::Zero(), std::move(v)));
  }
  const double body_top = c.depth + kPegGripGap;
  g.plug.push_back(Shape::box("peg", Vec3(0, 0, 0.5 * (hp + body_top)),
                              Vec3(half.x(), half.y(), 0.5 * (body_top - hp))));
  add_grip(g, c.depth, c.height, half + Vec2::Constant(kPegGripLip));
  return g;
}

double round_peg_free_play(const RoundPegConfig& c, double direction) {
  const double R = 0.5 * (c.diameter + c.clearance);
  const int n = round_hole_wall_count(R, c.clearance);
  // Along u the axis meets face i where n_i . p = clearance / 2: at clearance / 2 / (n_i . u)
  // for the face with the largest n_i . u.
  auto to_wall = [&](double a) {
    double most = -1.0;
    for (int i = 0; i < n; ++i) most = std::max(most, std::cos(a - 2.0 * kPi * i / n));
    return 0.5 * c.clearance / most;
  };
  return to_wall(direction) + to_wall(direction + kPi);
}

double rect_peg_free_play(const RectPegConfig& c, double direction) {
  const double most = std::max(std::abs(std::cos(direction)), std::abs(std::sin(direction)));
  return c.clearance / most;
}

}  // namespace smp::geometry
