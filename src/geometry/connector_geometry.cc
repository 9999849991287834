#include "smp/geometry/connector_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace smp::geometry {
namespace {

// Sources in the header. mm as published.
constexpr std::array<DConnectorTable, 5> kShells{{
    {DShell::kE, "DE-9", 'E', 9, {16.30e-3, 7.90e-3}, {16.92e-3, 8.30e-3}, 30.81e-3, 12.55e-3},
    {DShell::kA, "DA-15", 'A', 15, {24.60e-3, 7.90e-3}, {25.25e-3, 8.30e-3}, 39.14e-3, 12.55e-3},
    {DShell::kB, "DB-25", 'B', 25, {38.30e-3, 7.90e-3}, {38.96e-3, 8.30e-3}, 53.04e-3, 12.55e-3},
    {DShell::kC, "DC-37", 'C', 37, {54.80e-3, 7.90e-3}, {55.42e-3, 8.30e-3}, 69.32e-3, 12.55e-3},
    {DShell::kD, "DD-50", 'D', 50, {52.17e-3, 10.69e-3}, {52.81e-3, 11.09e-3}, 66.93e-3, 15.37e-3},
}};

constexpr double kPlugOverhang = 1.0e-3;     // m, the plug's D is this much longer than the cavity
constexpr double kHousingHeight = 15e-3;     // m, connector body above the D
constexpr double kFlankBoxOverlap = 0.2e-3;  // m, flank boxes reach this far over the centre box
constexpr double kFlankLeadIn = 0.2e-3;      // m, see ConnectorGeometry::flank_lead_in

Vec2 flank_direction() { return Vec2(std::sin(kFlankAngle), std::cos(kFlankAngle)); }  // up, +x

}  // namespace

const DConnectorTable& connector_table(DShell shell) noexcept {
  return kShells[static_cast<std::size_t>(shell)];
}

DOutline DOutline::from_size(double wide_width, double height) {
  const double c = std::cos(kFlankAngle), s = std::sin(kFlankAngle);
  DOutline d;
  d.normal = {Vec2(0, 1), Vec2(0, -1), Vec2(c, -s), Vec2(-c, -s)};
  // The +x flank passes through the wide side's corner (wide_width / 2, height / 2).
  const double flank = 0.5 * wide_width * c - 0.5 * height * s;
  d.offset = {0.5 * height, 0.5 * height, flank, flank};
  return d;
}

DOutline DOutline::grown(double distance) const {
  DOutline d = *this;
  for (double& o : d.offset) o += distance;
  return d;
}

double DOutline::half_width_at(double y) const {
  // normal[2] . (x, y) = offset[2]
  return (offset[2] - normal[2].y() * y) / normal[2].x();
}

std::array<Vec3, 8> Box::corners() const {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  std::array<Vec3, 8> out;
  int i = 0;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1})
        out[i++] = center + R * Vec3(sx * half_size.x(), sy * half_size.y(), sz * half_size.z());
  return out;
}

ConnectorGeometry make_connector_geometry(const PartConfig& part, const DsubConfig& c) {
  if (!(c.clearance > 0.0)) throw std::invalid_argument("dsub.clearance must be > 0 m");
  if (!(c.depth > 0.0)) throw std::invalid_argument("dsub.depth must be > 0 m");
  if (!(part.wall_thickness > 0.0))
    throw std::invalid_argument("part.wall_thickness must be > 0 m");
  if (!(part.base_thickness > 0.0))
    throw std::invalid_argument("part.base_thickness must be > 0 m");

  ConnectorGeometry g;
  g.table = &connector_table(c.shell);
  g.clearance = c.clearance;
  g.depth = c.depth;
  g.d_length = c.depth + kPlugOverhang;
  g.plug = DOutline::from_size(g.table->socket_shell.wide_width, g.table->socket_shell.height);
  g.cavity = g.plug.grown(0.5 * c.clearance);
  g.receptacle_outside = g.cavity.grown(part.wall_thickness);

  const Vec2 u = flank_direction();
  const double sin_f = std::sin(kFlankAngle), cos_f = std::cos(kFlankAngle);

  // The plug's D, z from 0 (tip) to d_length.
  {
    const double h = g.plug.height();
    const double half_l = 0.5 * g.d_length;
    const Vec2 bottom(0.5 * g.plug.narrow_width(), -0.5 * h);  // the +x flank's narrow end
    g.plug_d[0] = {Vec3(0, 0, half_l), 0.0, Vec3(bottom.x(), 0.5 * h, half_l)};
    // Flank box: its outer face on the flank from the narrow end up to where its inner top
    // corner meets the wide side; thick enough to reach over the centre box everywhere.
    const double t = h * sin_f + kFlankBoxOverlap;
    const double s = (h - t * sin_f) / cos_f;
    const Vec2 centre = bottom + 0.5 * s * u - 0.5 * t * g.plug.normal[2];
    g.flank_lead_in = kFlankLeadIn;
    const double flank_z = 0.5 * (g.d_length + kFlankLeadIn),
                 flank_half = 0.5 * (g.d_length - kFlankLeadIn);
    g.plug_d[1] = {Vec3(centre.x(), centre.y(), flank_z), -kFlankAngle,
                   Vec3(0.5 * t, 0.5 * s, flank_half)};
    g.plug_d[2] = {Vec3(-centre.x(), centre.y(), flank_z), kFlankAngle,
                   Vec3(0.5 * t, 0.5 * s, flank_half)};
    const double half_h = 0.5 * kHousingHeight;
    g.housing = {Vec3(0, 0, g.d_length + half_h), 0.0,
                 Vec3(0.5 * g.table->flange_width, 0.5 * g.table->flange_height, half_h)};
  }

  // The receptacle's walls, z from -depth to 0. Each wall's inner face is a side of the cavity;
  // where two walls meet they overlap inside the wall band and never stand out of the outline
  // (at most they leave a small notch at an outer corner).
  {
    const double tw = part.wall_thickness;
    const double yc = g.cavity.offset[0];  // the cavity's long sides at y = +-yc
    const double half_z = 0.5 * g.depth;
    const DOutline& out = g.receptacle_outside;
    g.walls[0] = {Vec3(0, yc + 0.5 * tw, -half_z), 0.0,
                  Vec3(out.half_width_at(yc), 0.5 * tw, half_z)};
    g.walls[1] = {Vec3(0, -yc - 0.5 * tw, -half_z), 0.0,
                  Vec3(out.half_width_at(-yc - tw), 0.5 * tw, half_z)};
    const double reach = 0.5 * tw;  // past each cavity corner, along the flank
    const Vec2 a = Vec2(g.cavity.half_width_at(-yc), -yc) - reach * u;
    const Vec2 b = Vec2(g.cavity.half_width_at(yc), yc) + reach * u;
    const Vec2 centre = 0.5 * (a + b) + 0.5 * tw * g.cavity.normal[2];
    const double half_len = 0.5 * (b - a).norm();
    g.walls[2] = {Vec3(centre.x(), centre.y(), -half_z), -kFlankAngle,
                  Vec3(0.5 * tw, half_len, half_z)};
    g.walls[3] = {Vec3(-centre.x(), centre.y(), -half_z), kFlankAngle,
                  Vec3(0.5 * tw, half_len, half_z)};
    // The base: the flange footprint, or larger if thick walls stand out of it.
    const double half_x = std::max(0.5 * g.table->flange_width, 0.5 * out.wide_width() + 1e-3);
    const double half_y = std::max(0.5 * g.table->flange_height, 0.5 * out.height() + 1e-3);
    g.base = {Vec3(0, 0, -g.depth - 0.5 * part.base_thickness), 0.0,
              Vec3(half_x, half_y, 0.5 * part.base_thickness)};
  }
  return g;
}

PartGeometry make_dsub_geometry(const PartConfig& part, const DsubConfig& c) {
  const ConnectorGeometry g = make_connector_geometry(part, c);
  PartGeometry p;
  p.name = g.table->name;
  const auto shape = [](const char* name, const Box& b) {
    return Shape::yawed_box(name, b.center, b.yaw, b.half_size);
  };
  const char* plug_names[3] = {"d", "flank_px", "flank_nx"};
  for (int i = 0; i < 3; ++i) p.plug.push_back(shape(plug_names[i], g.plug_d[i]));
  p.plug.push_back(shape("housing", g.housing));
  const char* wall_names[4] = {"wall_wide", "wall_narrow", "wall_flank_px", "wall_flank_nx"};
  for (int i = 0; i < 4; ++i) p.fixture.push_back(shape(wall_names[i], g.walls[i]));
  p.fixture.push_back(shape("base", g.base));
  p.grasp_point = g.grasp_point();
  p.inertia_box = 2.0 * g.housing.half_size;
  p.depth = g.depth;
  p.mating_face_height = part.base_thickness + g.depth;
  p.outline.normals.assign(g.cavity.normal.begin(), g.cavity.normal.end());
  p.outline.offsets.assign(g.cavity.offset.begin(), g.cavity.offset.end());
  p.contacts = g.table->contacts;
  p.grip_reach = g.housing.half_size.z();  // the jaws hold the housing's full height
  return p;
}

}  // namespace smp::geometry
