#include "smp/sim/mjcf.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "smp/geometry/connector_geometry.h"
#include "smp/geometry/peg_geometry.h"
#include "smp/sim/arm_mjcf.h"
#include "smp/sim/arm_model.h"
#include "smp/sim/mjcf_part.h"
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

// ---- what only a camera sees (MjcfPurpose::kRendering) ----

// The renderer's settings, a gridded table's texture, and the colours of the cell's parts.
std::string render_head() {
  return "  <visual>\n    <quality shadowsize=\"2048\" offsamples=\"4\"/>\n"
         "    <map znear=\"0.002\" zfar=\"20\" shadowclip=\"0.6\"/>\n"
         "    <headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.45 0.45 0.45\" "
         "specular=\"0.1 0.1 0.1\"/>\n  </visual>\n"
         "  <asset>\n    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" "
         "rgb1=\"0.80 0.82 0.84\" rgb2=\"0.70 0.72 0.75\" width=\"256\" height=\"256\" "
         "mark=\"edge\" markrgb=\"0.55 0.57 0.6\"/>\n"
         "    <material name=\"table\" texture=\"grid\" texrepeat=\"100 100\" "
         "reflectance=\"0\"/>\n  </asset>\n";
}

// Two lights above the fixture, one casting shadows.
std::string render_lights(const CellLayout& l) {
  const Vec3 r = l.task_T_receptacle.position;
  return fmt::format(
      "    <light name=\"key\" pos=\"{}\" dir=\"-0.3 0.4 -1\" castshadow=\"true\" "
      "diffuse=\"0.55 0.55 0.55\"/>\n    <light name=\"fill\" pos=\"{}\" dir=\"0.4 -0.3 -1\" "
      "castshadow=\"false\" diffuse=\"0.3 0.3 0.3\"/>\n",
      vec(r + Vec3(0.15, -0.2, 0.5)), vec(r + Vec3(-0.2, 0.15, 0.4)));
}

// The flange's disc and the sensor's body (flange frame), then the gripper (tool body's frame:
// origin at the sensor's measuring point, the jaws' centre `reach` below): a wrist, a palm and
// two jaws closing on the plug along y, the palm and jaws translucent (the part shows through).
std::string flange_visuals(const WorldConfig& c) {
  const double gap = c.servo.flange_to_sensor;  // m, flange face to the measuring point
  return fmt::format(
      "      <geom name=\"flange_disc\" type=\"cylinder\" size=\"0.04 0.004\" pos=\"0 0 0.004\" "
      "group=\"1\" rgba=\"0.45 0.47 0.5 1\"/>\n      <geom name=\"sensor_body\" "
      "type=\"cylinder\" size=\"0.035 {}\" pos=\"0 0 {}\" group=\"1\" rgba=\"0.2 0.22 0.25 1\"/>\n",
      0.5 * gap, -0.5 * gap);
}

std::string gripper_visuals(const WorldConfig& c, const CellLayout& l) {
  const geometry::PartGeometry& g = l.geometry;
  const double reach = c.grasp.sensor_to_grasp;  // m
  // m: the plug's half width across the jaws and along them, about the grasp point.
  const double half_y = std::max(geometry::support(g.plug, Vec3::UnitY()),
                                 geometry::support(g.plug, -Vec3::UnitY())) -
                        std::abs(g.grasp_point.y());
  const double half_x = std::min(0.012, std::max(geometry::support(g.plug, Vec3::UnitX()),
                                                 geometry::support(g.plug, -Vec3::UnitX())));
  const double jaw = 0.004;                                      // m, a jaw's thickness
  const double jaw_half_height = std::max(g.grip_reach, 0.004);  // m
  const double palm_z = -reach + jaw_half_height + 0.003;        // m, the palm's centre
  const double wrist = std::max(0.0, -palm_z - 0.003);           // m, the palm's top to the sensor
  std::string x;
  for (const int side : {-1, 1}) {
    fmt::format_to(std::back_inserter(x),
                   "        <geom name=\"jaw_{}\" type=\"box\" size=\"{} {} {}\" pos=\"0 {} {}\" "
                   "group=\"1\" rgba=\"0.25 0.27 0.3 0.35\"/>\n",
                   side < 0 ? "left" : "right", half_x, 0.5 * jaw, jaw_half_height,
                   side * (half_y + 0.5 * jaw), -reach);
  }
  fmt::format_to(std::back_inserter(x),
                 "        <geom name=\"palm\" type=\"box\" size=\"{} {} 0.003\" pos=\"0 0 {}\" "
                 "group=\"1\" rgba=\"0.25 0.27 0.3 0.35\"/>\n",
                 half_x, half_y + jaw, palm_z);
  if (wrist > 0.0) {
    fmt::format_to(std::back_inserter(x),
                   "        <geom name=\"wrist\" type=\"cylinder\" size=\"0.012 {}\" "
                   "pos=\"0 0 {}\" group=\"1\" rgba=\"0.55 0.57 0.6 1\"/>\n",
                   0.5 * wrist, -0.5 * wrist);
  }
  return x;
}

}  // namespace

geometry::PartGeometry make_part_geometry(const WorldConfig& c) {
  switch (c.part.kind) {
    case geometry::PartKind::kDsub: return geometry::make_dsub_geometry(c.part, c.dsub);
    case geometry::PartKind::kRoundPeg:
      return geometry::make_round_peg_geometry(c.part, c.round_peg);
    case geometry::PartKind::kRectPeg: return geometry::make_rect_peg_geometry(c.part, c.rect_peg);
    case geometry::PartKind::kMjcf: return make_mjcf_part_geometry(c.mjcf);
  }
  throw std::invalid_argument("part.kind: not a part kind");
}

CellLayout make_layout(const WorldConfig& c) {
  validate(c);
  CellLayout l;
  l.geometry = make_part_geometry(c);
  const ReceptacleConfig& r = c.receptacle;
  l.task_T_receptacle = Pose(Vec3(r.x, r.y, l.geometry.mating_face_height),
                             Quat(Eigen::AngleAxisd(r.tilt_y, Vec3::UnitY())) *
                                 Quat(Eigen::AngleAxisd(r.tilt_x, Vec3::UnitX())) *
                                 Quat(Eigen::AngleAxisd(r.yaw, Vec3::UnitZ())));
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

std::string make_mjcf(const WorldConfig& c, const CellLayout& l, MjcfPurpose purpose) {
  const bool rendering = purpose == MjcfPurpose::kRendering;
  const geometry::PartGeometry& g = l.geometry;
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
  for (const geometry::Shape& s : g.fixture) meshes += mjcf_mesh_asset(s, "fixture_");
  for (const geometry::Shape& s : g.plug) meshes += mjcf_mesh_asset(s, "plug_");
  if (!meshes.empty()) fmt::format_to(out, "  <asset>\n    {}\n  </asset>\n", meshes);
  if (rendering) x += render_head();

  fmt::format_to(out, "  <worldbody>\n");
  fmt::format_to(out,
                 "    <geom name=\"table\" type=\"plane\" size=\"1 1 0.01\" contype=\"{}\" "
                 "conaffinity=\"{}\"{}/>\n",
                 kWorldType, kWorldAffinity, rendering ? " material=\"table\"" : "");
  if (rendering) x += render_lights(l);
  // The receptacle: fixed (a body without joints is part of the world).
  fmt::format_to(out, "    <body name=\"receptacle\" pos=\"{}\" quat=\"{}\">\n",
                 vec(l.task_T_receptacle.position), quat(l.task_T_receptacle.orientation));
  for (const geometry::Shape& s : g.fixture)
    fmt::format_to(out, "      {}\n", mjcf_geom(s, "fixture_", Vec3::Zero(), world));
  fmt::format_to(out, "    </body>\n");

  const Pose& f = l.task_T_flange_start;
  const bool arm = has_arm(c.robot);
  ArmMjcf chain;
  if (arm) {
    // The arm's links from its base, the flange on link 6 (the arm's own masses carry it).
    const ArmModel& model = arm_model(c.robot);
    chain = arm_mjcf(model.arm, arm_base_pose(c.arm), model.armature, rendering);
    x += chain.open;
    const Pose flange = link6_T_flange(model.arm, model.wrist_T_flange);
    fmt::format_to(out, "    <body name=\"{}\" pos=\"{}\" quat=\"{}\">\n", mjcf_names::kFlange,
                   vec(flange.position), quat(flange.orientation));
  } else {
    fmt::format_to(out, "    <body name=\"{}\" mocap=\"true\" pos=\"{}\" quat=\"{}\"/>\n",
                   mjcf_names::kTarget, vec(f.position), quat(f.orientation));
    fmt::format_to(out, "    <body name=\"{}\" pos=\"{}\" quat=\"{}\">\n", mjcf_names::kFlange,
                   vec(f.position), quat(f.orientation));
    fmt::format_to(out, "      <freejoint name=\"{}\"/>\n", mjcf_names::kFlange);
    fmt::format_to(out, "      <inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{}\"/>\n",
                   c.servo.flange_mass,
                   vec(box_inertia(c.servo.flange_mass, Vec3(0.08, 0.08, 0.03))));
  }
  if (rendering) x += flange_visuals(c);

  // Below the sensor: the gripper, its centre of mass half-way down to the jaws.
  const double reach = c.grasp.sensor_to_grasp;
  fmt::format_to(out, "      <body name=\"{}\" pos=\"{}\">\n", mjcf_names::kTool,
                 vec(l.flange_T_sensor.position));
  fmt::format_to(out, "        <inertial pos=\"0 0 {}\" mass=\"{}\" diaginertia=\"{}\"/>\n",
                 -0.5 * reach, c.grasp.gripper_mass,
                 vec(box_inertia(c.grasp.gripper_mass, Vec3(0.06, 0.04, reach))));
  fmt::format_to(out, "        <site name=\"{}\" pos=\"0 0 0\"/>\n", mjcf_names::kSensorSite);
  if (rendering) x += gripper_visuals(c, l);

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
  for (const geometry::Shape& s : g.plug)
    fmt::format_to(out, "          {}\n", mjcf_geom(s, "plug_", grasp, part));
  fmt::format_to(out, "          <site name=\"{}\" pos=\"{}\"/>\n", mjcf_names::kPlugTip,
                 vec(-grasp));
  fmt::format_to(out, "        </body>\n      </body>\n    </body>\n");
  x += chain.close;
  fmt::format_to(out, "  </worldbody>\n");

  if (!arm) {
    const ServoConfig& s = c.servo;
    fmt::format_to(out,
                   "  <equality>\n    <weld body1=\"{}\" body2=\"{}\" solref=\"{} {}\" "
                   "solimp=\"{}\"/>\n  </equality>\n",
                   mjcf_names::kTarget, mjcf_names::kFlange, s.weld_timeconst, s.weld_dampratio,
                   solimp(s.weld_solimp));
  }
  fmt::format_to(out, "</mujoco>\n");
  return x;
}

}  // namespace smp::sim
