#include "smp/sim/mjcf.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <stdexcept>

#include "smp/sim/connector_geometry.h"
#include "smp/sim/mjcf_part.h"
#include "smp/sim/peg_geometry.h"
#include "smp/sim/shape_mjcf.h"

namespace smp::sim {
namespace {

// Collision classes: world geoms (table, receptacle) touch the plug's geoms, nothing else does.
constexpr int kWorldType = 2, kWorldAffinity = 1;
constexpr int kPartType = 1, kPartAffinity = 2;

Quat from_rotation_vector(const Vec3& r) {
  const double angle = r.norm();
  return angle > 0.0 ? Quat(Eigen::AngleAxisd(angle, r / angle)) : Quat::Identity();
}

// fmt writes the shortest text that reads back to the same double.
std::string vec(const Vec3& v) { return fmt::format("{} {} {}", v.x(), v.y(), v.z()); }
std::string quat(const Quat& q) { return fmt::format("{} {} {} {}", q.w(), q.x(), q.y(), q.z()); }
std::string solimp(const std::array<double, 5>& s) {
  return fmt::format("{} {} {} {} {}", s[0], s[1], s[2], s[3], s[4]);
}

// Principal moments (kg m^2) of a solid box of the given full sizes (m).
Vec3 box_inertia(double mass, const Vec3& size) {
  const Vec3 s2 = size.cwiseProduct(size);
  return mass / 12.0 * Vec3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
}

}  // namespace

PartGeometry make_part_geometry(const WorldConfig& c) {
  switch (c.part.kind) {
    case PartKind::kDsub: return make_dsub_geometry(c.part, c.dsub);
    case PartKind::kRoundPeg: return make_round_peg_geometry(c.part, c.round_peg);
    case PartKind::kRectPeg: return make_rect_peg_geometry(c.part, c.rect_peg);
    case PartKind::kMjcf: return make_mjcf_part_geometry(c.mjcf);
  }
  throw std::invalid_argument("part.kind: not a part kind");
}

CellLayout make_layout(const WorldConfig& c) {
  validate(c);
  CellLayout l;
  l.geometry = make_part_geometry(c);
  l.task_T_receptacle = Pose(Vec3(c.receptacle.x, c.receptacle.y, l.geometry.mating_face_height),
                             Quat(Eigen::AngleAxisd(c.receptacle.yaw, Vec3::UnitZ())));
  l.flange_T_sensor = Pose(Vec3(0, 0, -c.servo.flange_to_sensor), Quat::Identity());
  l.sensor_T_grasp = Pose(Vec3(0, 0, -c.grasp.sensor_to_grasp), Quat::Identity());
  l.grasp_T_tool = Pose(-l.geometry.grasp_point, Quat::Identity());
  l.flange_T_tool = l.flange_T_sensor * l.sensor_T_grasp * l.grasp_T_tool;
  const Quat q =
      from_rotation_vector(c.start.rotation_error) * from_rotation_vector(c.start.rotation);
  l.task_T_tool_start =
      Pose(l.task_T_receptacle.position + c.start.position + c.start.position_error, q);
  l.task_T_flange_start = l.task_T_tool_start * l.flange_T_tool.inverse();
  return l;
}

std::string make_mjcf(const WorldConfig& c, const CellLayout& l) {
  const PartGeometry& g = l.geometry;
  const PhysicsConfig& p = c.physics;
  std::string x;
  x.reserve(8192);
  auto out = std::back_inserter(x);
  const GeomClass world{kWorldType, kWorldAffinity}, part{kPartType, kPartAffinity};

  fmt::format_to(out, "<mujoco model=\"smp_cell {}\">\n", g.name);
  fmt::format_to(out, "  <compiler angle=\"radian\"/>\n");
  fmt::format_to(out,
                 "  <option timestep=\"{}\" gravity=\"0 0 {}\" integrator=\"Euler\" "
                 "cone=\"elliptic\" solver=\"Newton\" iterations=\"{}\" tolerance=\"{}\" "
                 "noslip_iterations=\"0\" mpr_tolerance=\"{}\"/>\n",
                 p.timestep, -p.gravity, p.solver_iterations, p.solver_tolerance,
                 kConvexCollisionTolerance);
  fmt::format_to(out, "  <size njmax=\"{}\" nconmax=\"{}\"/>\n", p.max_constraints, p.max_contacts);
  fmt::format_to(out,
                 "  <default>\n    <geom condim=\"3\" friction=\"{} 0.005 0.0001\" margin=\"0\" "
                 "gap=\"0\" solimp=\"{}\" solref=\"{} {}\" contype=\"0\" conaffinity=\"0\"/>\n"
                 "  </default>\n",
                 c.part.friction, solimp(p.contact_solimp), contact_timeconst(p),
                 p.contact_dampratio);
  std::string meshes;
  for (const Shape& s : g.fixture) meshes += mjcf_mesh_asset(s, "fixture_");
  for (const Shape& s : g.plug) meshes += mjcf_mesh_asset(s, "plug_");
  if (!meshes.empty()) fmt::format_to(out, "  <asset>\n    {}\n  </asset>\n", meshes);

  fmt::format_to(out, "  <worldbody>\n");
  fmt::format_to(out,
                 "    <geom name=\"table\" type=\"plane\" size=\"1 1 0.01\" contype=\"{}\" "
                 "conaffinity=\"{}\"/>\n",
                 kWorldType, kWorldAffinity);
  // The receptacle: fixed (a body without joints is part of the world).
  fmt::format_to(out, "    <body name=\"receptacle\" pos=\"{}\" quat=\"{}\">\n",
                 vec(l.task_T_receptacle.position), quat(l.task_T_receptacle.orientation));
  for (const Shape& s : g.fixture)
    fmt::format_to(out, "      {}\n", mjcf_geom(s, "fixture_", Vec3::Zero(), world));
  fmt::format_to(out, "    </body>\n");

  const Pose& f = l.task_T_flange_start;
  fmt::format_to(out, "    <body name=\"{}\" mocap=\"true\" pos=\"{}\" quat=\"{}\"/>\n",
                 mjcf_names::kTarget, vec(f.position), quat(f.orientation));
  fmt::format_to(out, "    <body name=\"{}\" pos=\"{}\" quat=\"{}\">\n", mjcf_names::kFlange,
                 vec(f.position), quat(f.orientation));
  fmt::format_to(out, "      <freejoint name=\"{}\"/>\n", mjcf_names::kFlange);
  fmt::format_to(out, "      <inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{}\"/>\n",
                 c.servo.flange_mass,
                 vec(box_inertia(c.servo.flange_mass, Vec3(0.08, 0.08, 0.03))));

  // Below the sensor: the gripper, its centre of mass half-way down to the jaws.
  const double reach = c.grasp.sensor_to_grasp;
  fmt::format_to(out, "      <body name=\"{}\" pos=\"{}\">\n", mjcf_names::kTool,
                 vec(l.flange_T_sensor.position));
  fmt::format_to(out, "        <inertial pos=\"0 0 {}\" mass=\"{}\" diaginertia=\"{}\"/>\n",
                 -0.5 * reach, c.grasp.gripper_mass,
                 vec(box_inertia(c.grasp.gripper_mass, Vec3(0.06, 0.04, reach))));
  fmt::format_to(out, "        <site name=\"{}\" pos=\"0 0 0\"/>\n", mjcf_names::kSensorSite);

  // The part, origin at the jaws' centre = the housing's centre, its centre of mass.
  const Vec3& grasp = g.grasp_point;
  fmt::format_to(out, "        <body name=\"{}\" pos=\"{}\">\n", mjcf_names::kPlug,
                 vec(l.sensor_T_grasp.position));
  if (c.grasp.kind == GraspKind::kCompliant) {
    const char* axes[3] = {"1 0 0", "0 1 0", "0 0 1"};
    for (int i = 0; i < 3; ++i)
      fmt::format_to(out,
                     "          <joint name=\"{}\" type=\"slide\" axis=\"{}\" stiffness=\"{}\" "
                     "damping=\"{}\"/>\n",
                     mjcf_names::kGraspJoints[i], axes[i], c.grasp.linear_stiffness,
                     c.grasp.linear_damping);
    for (int i = 0; i < 3; ++i)
      fmt::format_to(out,
                     "          <joint name=\"{}\" type=\"hinge\" axis=\"{}\" stiffness=\"{}\" "
                     "damping=\"{}\" armature=\"{}\"/>\n",
                     mjcf_names::kGraspJoints[3 + i], axes[i], c.grasp.angular_stiffness,
                     c.grasp.angular_damping, c.grasp.hinge_armature);
  }
  fmt::format_to(out, "          <inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{}\"/>\n",
                 c.part.mass, vec(box_inertia(c.part.mass, g.inertia_box)));
  for (const Shape& s : g.plug)
    fmt::format_to(out, "          {}\n", mjcf_geom(s, "plug_", grasp, part));
  fmt::format_to(out, "          <site name=\"{}\" pos=\"{}\"/>\n", mjcf_names::kPlugTip,
                 vec(-grasp));
  fmt::format_to(out, "        </body>\n      </body>\n    </body>\n  </worldbody>\n");

  const ServoConfig& s = c.servo;
  fmt::format_to(out,
                 "  <equality>\n    <weld body1=\"{}\" body2=\"{}\" solref=\"{} {}\" "
                 "solimp=\"{}\"/>\n  </equality>\n",
                 mjcf_names::kTarget, mjcf_names::kFlange, s.weld_timeconst, s.weld_dampratio,
                 solimp(s.weld_solimp));
  fmt::format_to(out, "</mujoco>\n");
  return x;
}

}  // namespace smp::sim
