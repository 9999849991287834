#include "smp/sim/mjcf_part.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mjcf_files.h"
#include "mjcf_places.h"
#include "mujoco_load.h"
#include "smp/config/params.h"
#include "smp/diagnostics/diagnostics.h"
#include "smp/spatial/pose.h"

namespace smp::sim {
namespace {

constexpr double kMaxPartReach = 1.0;  // m, from the tip or mating site: the table's half size

template <class... Args>
[[noreturn]] void refuse(fmt::format_string<Args...> text, Args&&... args) {
  throw std::invalid_argument(fmt::format(text, std::forward<Args>(args)...));
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// An MJCF file compiled by MuJoCo, with its kinematics at the reference pose (qpos0).
struct LoadedModel {
  std::string file;  // as the world file names it, for messages
  std::unique_ptr<mjModel, ModelDeleter> m;
  std::unique_ptr<mjData, DataDeleter> d;

  std::string name(int type, int id) const {
    const char* n = mj_id2name(m.get(), type, id);
    return n != nullptr ? n : "";
  }
  std::vector<std::string> names(int type, int count) const {
    std::vector<std::string> out;
    for (int i = 0; i < count; ++i)
      if (!name(type, i).empty()) out.push_back(name(type, i));
    return out;
  }
  bool inside(int body, int root) const {  // body is root or below it
    for (int b = body; b > 0; b = m->body_parentid[b])
      if (b == root) return true;
    return body == root;
  }
  Pose site_pose(int site) const { return pose(d->site_xpos + 3 * site, d->site_xmat + 9 * site); }
  Pose geom_pose(int geom) const { return pose(d->geom_xpos + 3 * geom, d->geom_xmat + 9 * geom); }

 private:
  static Pose pose(const double* position, const double* xmat) {  // MuJoCo's row-major 3x3
    Mat3 r;
    r << xmat[0], xmat[1], xmat[2], xmat[3], xmat[4], xmat[5], xmat[6], xmat[7], xmat[8];
    return Pose(Vec3(position[0], position[1], position[2]), Quat(r));
  }
};

// MuJoCo's message on one line: its line breaks and runs of blanks as one space.
std::string one_line(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool blank = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (!blank)
      out += c;
    else if (!out.empty() && out.back() != ' ')
      out += ' ';
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

LoadedModel load(const std::string& file, const std::string& field) {
  if (file.empty()) refuse("{}: name the MJCF file of the part (part.kind: mjcf)", field);
  // A folder, a device, a pipe or a huge file, as the model, an include or an asset, and too many
  // geoms are refused before MuJoCo opens any of them.
  check_mjcf_files(file, field);
  char error[1024] = "";
  LoadedModel out;
  out.file = file;
  out.m.reset(load_xml_serialized(file.c_str(), nullptr, error, sizeof error));
  if (!out.m) refuse("{}: {}: not an MJCF model MuJoCo loads ({})", field, file, one_line(error));
  if (out.m->nmesh > kMaxPartMeshes)
    refuse("{}: {} has {} meshes, more than the {} a part may have", field, file, out.m->nmesh,
           kMaxPartMeshes);
  if (out.m->nmeshvert > kMaxPartMeshVertices)
    refuse(
        "{}: {}'s meshes have {} vertices, more than the {} a part may have (each contact "
        "with a mesh costs the cell's step: decimate it)",
        field, file, out.m->nmeshvert, kMaxPartMeshVertices);
  out.d.reset(mj_makeData(out.m.get()));
  if (!out.d) refuse("{}: {}: MuJoCo cannot allocate its data", field, file);
  mj_kinematics(out.m.get(), out.d.get());
  mj_comPos(out.m.get(), out.d.get());
  return out;
}

int find(const LoadedModel& x, int type, int count, const std::string& wanted,
         const std::string& field, const char* what) {
  const int id = wanted.empty() ? -1 : mj_name2id(x.m.get(), type, wanted.c_str());
  if (id >= 0) return id;
  const std::vector<std::string> all = x.names(type, count);
  refuse("{}: {} has no {} named '{}'{}", field, x.file, what, wanted,
         all.empty() ? fmt::format(" (it has no named {})", what) : did_you_mean(wanted, all));
}

// The body named by `field`, and the site on it (or below it) named by `site_field`.
struct Owner {
  int body = 0;
  int site = 0;
};
Owner find_owner(const LoadedModel& x, const std::string& body, const std::string& body_field,
                 const std::string& site, const std::string& site_field, const char* role) {
  Owner o;
  o.body = find(x, mjOBJ_BODY, x.m->nbody, body, body_field, "body");
  if (o.body == 0)
    refuse("{}: 'world' is MuJoCo's world body; name the {}'s own body", body_field, role);
  o.site = find(x, mjOBJ_SITE, x.m->nsite, site, site_field, "site");
  const int on = x.m->site_bodyid[o.site];
  if (!x.inside(on, o.body))
    refuse("{}: site '{}' is on body '{}', which is not the {} body '{}' nor below it", site_field,
           site, x.name(mjOBJ_BODY, on), role, body);
  for (int b = 0; b < x.m->nbody; ++b) {
    if (b == o.body || !x.inside(b, o.body) || x.m->body_jntnum[b] == 0) continue;
    refuse(
        "{}: body '{}' below the {} body '{}' has a joint ('{}'): the {} is one "
        "rigid piece (only the {} body itself may have one, which the cell ignores)",
        body_field, x.name(mjOBJ_BODY, b), role, body, x.name(mjOBJ_JOINT, x.m->body_jntadr[b]),
        role, role);
  }
  return o;
}

// The collision geoms of the body and the bodies below it, in the frame `frame` (world frame of
// the file).
std::vector<geometry::Shape> shapes_of(const LoadedModel& x, int body, const Pose& frame,
                                       const std::string& field, const char* role) {
  static constexpr const char* kTypeNames[] = {"plane",     "height field", "sphere", "capsule",
                                               "ellipsoid", "cylinder",     "box",    "mesh"};
  std::vector<geometry::Shape> out;
  const mjModel* m = x.m.get();
  for (int g = 0; g < m->ngeom; ++g) {
    if (!x.inside(m->geom_bodyid[g], body)) continue;
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // visual
    const std::string name = x.name(mjOBJ_GEOM, g);
    const std::string shown = name.empty() ? fmt::format("#{}", g) : "'" + name + "'";
    const int type = m->geom_type[g];
    if (type != mjGEOM_SPHERE && type != mjGEOM_CAPSULE && type != mjGEOM_ELLIPSOID &&
        type != mjGEOM_CYLINDER && type != mjGEOM_BOX && type != mjGEOM_MESH)
      refuse(
          "{}: geom {} of the {} is a {}: a part is made of boxes, spheres, "
          "capsules, cylinders, ellipsoids and meshes (the cell has its own table)",
          field, shown, role,
          type >= 0 && type <= mjGEOM_MESH ? kTypeNames[type] : "geom of no kind");
    const Pose p = frame.inverse() * x.geom_pose(g);
    const double* size = m->geom_size + 3 * g;
    geometry::Shape s = geometry::Shape::box(
        name.empty() ? fmt::format("geom{}", g) : fmt::format("{}_{}", g, name), p.position,
        Vec3(size[0], size[1], size[2]), p.orientation);
    switch (type) {
      case mjGEOM_SPHERE:
        s.kind = geometry::Shape::Kind::kSphere;
        s.half_size = Vec3::Constant(size[0]);
        break;
      case mjGEOM_CAPSULE:
      case mjGEOM_CYLINDER:
        s.kind = type == mjGEOM_CAPSULE ? geometry::Shape::Kind::kCapsule
                                        : geometry::Shape::Kind::kCylinder;
        s.half_size = Vec3(size[0], size[0], size[1]);
        break;
      case mjGEOM_ELLIPSOID: s.kind = geometry::Shape::Kind::kEllipsoid; break;
      case mjGEOM_MESH: {
        s.kind = geometry::Shape::Kind::kConvexMesh;
        s.half_size = Vec3::Zero();
        const int mesh = m->geom_dataid[g];
        const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
        for (int i = 0; i < m->mesh_vertnum[mesh]; ++i)  // the geom's frame (MuJoCo's, centred)
          s.vertices.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
        break;
      }
      default: break;  // a box
    }
    // The cell is a 1 m table: a geom that reaches farther (or not a finite number) is a typo.
    for (int i = 0; i < 6; ++i) {
      const double r = geometry::support(s, (i < 3 ? 1.0 : -1.0) * Vec3::Unit(i % 3));
      if (!std::isfinite(r))
        refuse(
            "{}: {}: geom {} of the {} is not where a finite number puts it (its size, position "
            "or a vertex of its mesh gives {} m)",
            field, mjcf_geom_place(x.file, m, g), shown, role, r);
      if (!(std::abs(r) <= kMaxPartReach))
        refuse(
            "{}: {}: geom {} of the {} reaches {} m from its site: a part is within "
            "{} m of it",
            field, mjcf_geom_place(x.file, m, g), shown, role, r, kMaxPartReach);
    }
    out.push_back(std::move(s));
  }
  if (out.empty())
    refuse(
        "{}: the {} body '{}' in {} has no geom that collides (every geom has "
        "contype and conaffinity 0, or it has none)",
        field, role, x.name(mjOBJ_BODY, body), x.file);
  return out;
}

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

}  // namespace

geometry::PartGeometry make_mjcf_part_geometry(const geometry::MjcfPartConfig& c) {
  const LoadedModel plug_file = load(c.file, "mjcf.file");
  const bool one_file = c.fixture_file.empty() || c.fixture_file == c.file;
  const LoadedModel fixture_file =
      one_file ? LoadedModel{} : load(c.fixture_file, "mjcf.fixture_file");
  const LoadedModel& fx = one_file ? plug_file : fixture_file;

  const Owner plug =
      find_owner(plug_file, c.plug_body, "mjcf.plug_body", c.tip_site, "mjcf.tip_site", "plug");
  const Owner fixture = find_owner(fx, c.fixture_body, "mjcf.fixture_body", c.mating_site,
                                   "mjcf.mating_site", "fixture");
  if (one_file && (fx.inside(fixture.body, plug.body) || fx.inside(plug.body, fixture.body)))
    refuse(
        "mjcf.fixture_body: '{}' and the plug body '{}' are {}: the plug and the "
        "fixture are separate bodies",
        c.fixture_body, c.plug_body,
        fixture.body == plug.body ? "the same body" : "one inside the other");
  if (!(c.depth > 0.0))
    refuse(
        "mjcf.depth = {}: give the seated tip's depth below the mating site "
        "(more than 0)",
        format_value(c.depth, Quantity::kLength));
  if (!(c.hole_radius > 0.0))
    refuse(
        "mjcf.hole_radius = {}: give the radius about the hole's axis within "
        "which the tip counts as in the hole (more than 0)",
        format_value(c.hole_radius, Quantity::kLength));

  geometry::PartGeometry g;
  const Pose tip = plug_file.site_pose(plug.site);
  const Pose mating = fx.site_pose(fixture.site);
  g.name = fmt::format("{} into {}, {}", c.plug_body, c.fixture_body, file_name(c.file));
  g.plug = shapes_of(plug_file, plug.body, tip, "mjcf.plug_body", "plug");
  g.fixture = shapes_of(fx, fixture.body, mating, "mjcf.fixture_body", "fixture");

  if (!c.grasp_site.empty()) {
    const int site =
        find(plug_file, mjOBJ_SITE, plug_file.m->nsite, c.grasp_site, "mjcf.grasp_site", "site");
    if (!plug_file.inside(plug_file.m->site_bodyid[site], plug.body))
      refuse("mjcf.grasp_site: site '{}' is not on the plug body '{}' nor below it", c.grasp_site,
             c.plug_body);
    g.grasp_point = (tip.inverse() * plug_file.site_pose(site)).position;
  } else {
    if (!(plug_file.m->body_subtreemass[plug.body] > 0.0))
      refuse(
          "mjcf.grasp_site: the plug body '{}' has no mass to find its centre "
          "of mass by: name the site where the jaws hold it",
          c.plug_body);
    const double* com = plug_file.d->subtree_com + 3 * plug.body;
    g.grasp_point = tip.inverse() * Vec3(com[0], com[1], com[2]);
  }

  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  g.inertia_box = Vec3(geometry::support(g.plug, x) + geometry::support(g.plug, -x),
                       geometry::support(g.plug, y) + geometry::support(g.plug, -y),
                       geometry::support(g.plug, z) + geometry::support(g.plug, -z));
  g.grip_reach = 0.5 * g.inertia_box.z();
  g.depth = c.depth;
  g.mating_face_height = geometry::support(g.fixture, -z);  // its lowest point on the table
  if (!(g.mating_face_height > 0.0))
    refuse(
        "mjcf.mating_site: nothing of the fixture '{}' is below its mating site "
        "'{}' (z out of the hole): the hole must go down into the fixture",
        c.fixture_body, c.mating_site);
  g.outline.radius = c.hole_radius;
  g.contacts = 0;
  return g;
}

}  // namespace smp::sim
