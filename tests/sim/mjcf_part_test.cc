// The user's own part (part.kind: mjcf): shapes read from an MJCF file land in the tip's and the
// mating site's frames wherever the file puts its bodies and sites, for every geom kind; the
// default grasp is the plug's centre of mass; bad files are refused at the world file's field
// with the MJCF file named; the shipped hex part loads and is drawn the same.
#include "smp/sim/mjcf_part.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "smp/geometry/peg_geometry.h"
#include "smp/sim/mjcf.h"
#include "smp/sim/shape_mjcf.h"
#include "smp/sim/world_file.h"

namespace smp::sim {
namespace {

std::string vec(const Vec3& v) { return fmt::format("{} {} {}", v.x(), v.y(), v.z()); }
std::string quat(const Quat& q) { return fmt::format("{} {} {} {}", q.w(), q.x(), q.y(), q.z()); }

Quat turned(double angle, const Vec3& axis) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

// A folder of its own for each test's files.
std::filesystem::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "mjcf_part" / info->name();
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

// The shapes as geoms of a body `frame` (pose in its parent) whose site `site` (pose in the
// body) is the shapes' owner frame: each geom at site * shape.
std::string body_xml(const std::string& name, const Pose& frame, const std::string& site,
                     const Pose& site_pose, const std::vector<geometry::Shape>& shapes,
                     const std::string& prefix, const std::string& extra = "") {
  std::string x = fmt::format("    <body name=\"{}\" pos=\"{}\" quat=\"{}\">\n", name,
                              vec(frame.position), quat(frame.orientation));
  x += fmt::format("      <site name=\"{}\" pos=\"{}\" quat=\"{}\"/>\n", site,
                   vec(site_pose.position), quat(site_pose.orientation));
  for (geometry::Shape s : shapes) {
    s.position = site_pose * s.position;
    s.orientation = site_pose.orientation * s.orientation;
    x += "      " + mjcf_geom(s, prefix, Vec3::Zero(), {1, 1}) + "\n";
  }
  return x + extra + "    </body>\n";
}

std::string model_xml(const std::vector<geometry::Shape>& plug,
                      const std::vector<geometry::Shape>& fixture, const std::string& bodies) {
  std::string assets;
  for (const geometry::Shape& s : plug) assets += "    " + mjcf_mesh_asset(s, "p_") + "\n";
  for (const geometry::Shape& s : fixture) assets += "    " + mjcf_mesh_asset(s, "f_") + "\n";
  return "<mujoco>\n  <compiler angle=\"radian\"/>\n  <asset>\n" + assets +
         "  </asset>\n  <worldbody>\n    <geom type=\"plane\" size=\"1 1 0.1\"/>\n" + bodies +
         "  </worldbody>\n</mujoco>\n";
}

// Two convex shapes are the same where their support functions agree in every direction: here,
// 200 random directions, to `tolerance` (m).
void expect_same_shape(const geometry::Shape& a, const geometry::Shape& b, double tolerance) {
  EXPECT_EQ(a.kind, b.kind) << a.name;
  std::mt19937 rng(7);
  std::normal_distribution<double> n;
  for (int i = 0; i < 200; ++i) {
    const Vec3 u = Vec3(n(rng), n(rng), n(rng)).normalized();
    ASSERT_NEAR(geometry::support(a, u), geometry::support(b, u), tolerance)
        << a.name << " along " << u.transpose();
  }
}

geometry::MjcfPartConfig config(const std::string& file) {
  geometry::MjcfPartConfig c;
  c.file = file;
  c.depth = 10e-3;
  c.hole_radius = 5e-3;
  return c;
}

// The built-in square peg's shapes (boxes and chamfer meshes), written as a user's file with
// both bodies turned and moved and their sites off the bodies' origins, come back as they were.
TEST(MjcfPart, ShapesComeBackInTheSitesFramesWhereverTheFilePutsThem) {
  const geometry::PartGeometry built =
      geometry::make_rect_peg_geometry(geometry::PartConfig{}, geometry::RectPegConfig{});
  const Pose plug_frame(Vec3(0.3, -0.2, 0.5), turned(2.0, Vec3(1, 2, 3)));
  const Pose tip_site(Vec3(0.01, 0.02, -0.03), turned(-0.7, Vec3(0, 1, 1)));
  const Pose fixture_frame(Vec3(-0.1, 0.05, 0.02), turned(0.4, Vec3(3, -1, 2)));
  const Pose mating_site(Vec3(0.0, -0.004, 0.012), turned(1.1, Vec3(-1, 0, 2)));
  const std::string grasp_site =
      fmt::format("      <site name=\"jaws\" pos=\"{}\"/>\n", vec(tip_site * built.grasp_point));
  const std::string file = write(test_dir() / "square.xml",
                                 model_xml(built.plug, built.fixture,
                                           body_xml("plug", plug_frame, "tip", tip_site, built.plug,
                                                    "p_", grasp_site + "      <freejoint/>\n") +
                                               body_xml("fixture", fixture_frame, "mating",
                                                        mating_site, built.fixture, "f_")));
  geometry::MjcfPartConfig c = config(file);
  c.grasp_site = "jaws";
  const geometry::PartGeometry g = make_mjcf_part_geometry(c);
  ASSERT_EQ(g.plug.size(), built.plug.size());
  ASSERT_EQ(g.fixture.size(), built.fixture.size());
  // MuJoCo keeps mesh vertices as floats: 1e-9 m is a 25,000th of the clearance.
  for (std::size_t i = 0; i < g.plug.size(); ++i) expect_same_shape(g.plug[i], built.plug[i], 1e-9);
  for (std::size_t i = 0; i < g.fixture.size(); ++i)
    expect_same_shape(g.fixture[i], built.fixture[i], 1e-9);
  EXPECT_LT((g.grasp_point - built.grasp_point).norm(), 1e-12);
  EXPECT_NEAR(g.mating_face_height, built.mating_face_height, 1e-9);
  EXPECT_DOUBLE_EQ(g.depth, 10e-3);
  EXPECT_TRUE(g.outline.contains(geometry::Vec2(4.9e-3, 0)));
  EXPECT_FALSE(g.outline.contains(geometry::Vec2(5.1e-3, 0)));
}

// Every geom kind MuJoCo collides as a convex shape, each turned its own way, read back; the
// grasp without a site is the centre of mass of a plug of one density (closed form: the
// volume-weighted centre of a box and a sphere).
TEST(MjcfPart, EveryConvexGeomKindAndTheCentreOfMass) {
  std::vector<geometry::Shape> plug{
      geometry::Shape::box("b", Vec3(0, 0, 0.01), Vec3(0.004, 0.003, 0.01),
                           turned(0.3, Vec3(0, 0, 1))),
      geometry::Shape::box("s", Vec3(0.002, 0, 0.025), Vec3::Zero())};
  plug[1].kind = geometry::Shape::Kind::kSphere;
  plug[1].half_size = Vec3::Constant(0.005);
  std::vector<geometry::Shape> fixture{
      geometry::Shape::cylinder("c", Vec3(0, 0, -0.005), 0.01, 0.005, turned(0.2, Vec3(1, 0, 0))),
      geometry::Shape::box("cap", Vec3(0.02, 0, -0.01), Vec3(0.002, 0.002, 0.006),
                           turned(0.5, Vec3(1, 1, 0))),
      geometry::Shape::box("ell", Vec3(-0.02, 0.01, -0.008), Vec3(0.003, 0.004, 0.005),
                           turned(1.0, Vec3(0, 1, 2))),
      geometry::Shape::convex_mesh("m", Vec3(0, 0.02, -0.01),
                                   {Vec3(0, 0, 0), Vec3(0.004, 0, 0), Vec3(0, 0.004, 0),
                                    Vec3(0, 0, 0.006), Vec3(0.003, 0.003, 0.004)})};
  fixture[1].kind = geometry::Shape::Kind::kCapsule;
  fixture[1].half_size.y() = fixture[1].half_size.x();
  fixture[2].kind = geometry::Shape::Kind::kEllipsoid;
  fixture[3].orientation = turned(0.8, Vec3(2, 1, 0));
  const std::string file = write(
      test_dir() / "kinds.xml",
      model_xml(plug, fixture,
                body_xml("plug", Pose(Vec3(0, 0, 0.1), turned(0.5, Vec3(1, 0, 0))), "tip",
                         Pose(Vec3(0, 0, 0.001), Quat::Identity()), plug, "p_") +
                    body_xml("fixture", Pose(Vec3(0, 0, 0.02), Quat::Identity()), "mating",
                             Pose(Vec3(0.001, 0, 0), turned(0.1, Vec3(0, 0, 1))), fixture, "f_")));
  const geometry::PartGeometry g = make_mjcf_part_geometry(config(file));
  ASSERT_EQ(g.plug.size(), 2u);
  ASSERT_EQ(g.fixture.size(), 4u);
  for (std::size_t i = 0; i < plug.size(); ++i) expect_same_shape(g.plug[i], plug[i], 1e-9);
  for (std::size_t i = 0; i < fixture.size(); ++i)
    expect_same_shape(g.fixture[i], fixture[i], 1e-9);
  const double box = 0.008 * 0.006 * 0.02, sphere = 4.0 / 3.0 * M_PI * 0.005 * 0.005 * 0.005;
  const Vec3 centre = (box * plug[0].position + sphere * plug[1].position) / (box + sphere);
  EXPECT_LT((g.grasp_point - centre).norm(), 1e-9) << g.grasp_point.transpose();
  EXPECT_NEAR(g.mating_face_height, geometry::support(fixture, -Vec3::UnitZ()), 1e-9);
  EXPECT_NEAR(g.inertia_box.z(), 0.03, 1e-9) << "the box's bottom to the sphere's top";
}

TEST(MjcfPart, TheShippedHexPartLoadsFromItsWorldFile) {
  const WorldLoad w = load_world_file(std::string(SMP_SOURCE_DIR) + "/worlds/hex_peg.yaml");
  ASSERT_TRUE(w.world) << w.diagnostics.text();
  EXPECT_TRUE(w.diagnostics.all().empty()) << w.diagnostics.text();
  const geometry::PartGeometry g = make_part_geometry(*w.world);
  EXPECT_EQ(g.name, "hex_shaft into hex_bore, hex_peg.xml");
  ASSERT_EQ(g.plug.size(), 1u) << "the visual marker is left out";
  EXPECT_EQ(g.fixture.size(), 13u) << "6 chamfers, 6 walls, the floor plate";
  // 10 mm across the shaft's flats; the bore 10.05 mm; the mouth 12 mm above the table.
  EXPECT_NEAR(geometry::support(g.plug, Vec3::UnitX()), 5e-3, 1e-9);
  EXPECT_NEAR(geometry::support(g.plug, turned(M_PI / 6, Vec3::UnitZ()) * Vec3::UnitX()),
              5e-3 / std::cos(M_PI / 6), 1e-9);
  EXPECT_NEAR(g.mating_face_height, 12e-3, 1e-9);
  EXPECT_LT((g.grasp_point - Vec3(0, 0, 10e-3)).norm(), 1e-9) << "the prism's centre";
  EXPECT_NEAR(g.grip_reach, 10e-3, 1e-9);
}

// Loads a world of part.kind mjcf whose mjcf: section is `section` (indented by two), from a
// world file in `dir`.
WorldLoad load_part_world(const std::filesystem::path& dir, const std::string& section) {
  const std::string text = "world: w\npart:\n  kind: mjcf\nmjcf:\n" + section;
  return load_world_text(text, (dir / "w.yaml").string());
}

std::string first_error(const WorldLoad& w) {
  return w.diagnostics.all().empty() ? "" : w.diagnostics.all()[0].text();
}

// A plug body with a box, a fixture body with a box below its site, and `extra` (XML) inside
// the plug's body, the fixture's, or beside them.
std::string small_model(const std::string& in_plug, const std::string& in_fixture,
                        const std::string& beside = "") {
  return "<mujoco>\n  <worldbody>\n    <body name=\"plug\">\n      <site name=\"tip\"/>\n"
         "      <geom type=\"box\" size=\"0.01 0.01 0.01\" pos=\"0 0 0.01\"/>\n" +
         in_plug +
         "    </body>\n    <body name=\"fixture\">\n      <site name=\"mating\"/>\n"
         "      <geom type=\"box\" size=\"0.01 0.01 0.01\" pos=\"0 0 -0.01\"/>\n" +
         in_fixture + "    </body>\n" + beside + "  </worldbody>\n</mujoco>\n";
}

TEST(MjcfPart, BadFilesAreRefusedAtTheirFieldNamingTheFile) {
  const auto dir = test_dir();
  const std::string at = (dir / "w.yaml").string(), in = dir.string();
  write(dir / "not_xml.xml", "part:\n  kind: dsub\n");
  write(dir / "urdf.xml", "<robot name=\"r\"><link name=\"a\"/></robot>\n");
  write(dir / "good.xml",
        small_model("", "",
                    "    <body name=\"ghost\">\n      <site name=\"ghost_site\"/>\n"
                    "      <geom type=\"box\" size=\"0.01 0.01 0.01\" contype=\"0\" "
                    "conaffinity=\"0\"/>\n    </body>\n"));
  write(dir / "joint.xml",
        small_model("      <body name=\"inner\">\n        <joint name=\"hinge\"/>\n"
                    "        <geom type=\"sphere\" size=\"0.01\"/>\n"
                    "      </body>\n",
                    ""));
  write(dir / "stl.xml",
        "<mujoco>\n  <asset><mesh name=\"m\" file=\"nope.stl\"/></asset>\n  <worldbody>\n"
        "    <body name=\"plug\"><site name=\"tip\"/><geom type=\"mesh\" mesh=\"m\"/></body>\n"
        "  </worldbody>\n</mujoco>\n");
  write(dir / "huge.xml", small_model("      <geom type=\"sphere\" size=\"2\"/>\n", ""));
  // A NaN is refused where it is written (MuJoCo 2.2 compiles it: a NaN inertial position left
  // the plug without mass); a geom too far is named at its line, here in an include and after a
  // body whose geom MuJoCo numbers after it.
  write(dir / "nan_size.xml", small_model("      <geom type=\"sphere\" size=\"nan\"/>\n", ""));
  write(dir / "nan_inertial.xml",
        small_model("      <inertial pos=\"nan 0 0\" mass=\"0.01\" diaginertia=\"1 1 1\"/>\n", ""));
  write(dir / "inf_pos.xml", small_model("", "      <site name=\"s\" pos=\"0 1e999 0\"/>\n"));
  write(dir / "far.xml", "<mujoco>\n  <geom name=\"far\" type=\"box\" size=\"1e300 0.01 0.01\"/>\n</mujoco>\n");
  write(dir / "far_included.xml",
        small_model("      <body name=\"inner\"><geom type=\"sphere\" size=\"0.001\"/></body>\n"
                    "      <include file=\"far.xml\"/>\n",
                    ""));
  // What follows the root element MuJoCo does not read (its <body> was taken for one: found by
  // fuzz/mjcf_part_fuzz.cc, a body closed that had not been opened).
  write(dir / "huge_then_more.xml",
        small_model("      <geom type=\"sphere\" size=\"2\"/>\n", "") +
            "<body name=\"stray\"><geom type=\"sphere\" size=\"1\"/></body>\n</body>\n");
  write(dir / "plane.xml",
        small_model("", "      <geom name=\"ground\" type=\"plane\" size=\"1 1 1\"/>\n"));
  const std::string ok = "  depth: 5 mm\n  hole_radius: 2 mm\n";
  struct Case {
    std::string section;
    std::string message;  // after "<dir>/w.yaml:"
  };
  const std::vector<Case> cases{
      // Not written: at the section's first field in the file.
      {ok, "5:10: error: mjcf.file: name the MJCF file of the part (part.kind: mjcf)"},
      {"  file: missing.xml\n" + ok,
       fmt::format("5:9: error: mjcf.file: {}/missing.xml: cannot read it (No such file or "
                   "directory)",
                   in)},
      {"  file: .\n" + ok, fmt::format("5:9: error: mjcf.file: {}/: is a directory", in)},
      {"  file: not_xml.xml\n" + ok,
       fmt::format("5:9: error: mjcf.file: {}/not_xml.xml: not an MJCF model MuJoCo loads (", in)},
      {"  file: urdf.xml\n" + ok,
       fmt::format("5:9: error: mjcf.plug_body: {}/urdf.xml has no body named 'plug'", in)},
      {"  file: good.xml\n  plug_body: plugg\n" + ok,
       fmt::format("6:14: error: mjcf.plug_body: {}/good.xml has no body named 'plugg'; did "
                   "you mean 'plug'?",
                   in)},
      {"  file: good.xml\n  tip_site: mating\n" + ok,
       "6:13: error: mjcf.tip_site: site 'mating' is on body 'fixture', which is not the plug "
       "body 'plug' nor below it"},
      {"  file: good.xml\n  tip_site: tap\n" + ok,
       fmt::format("6:13: error: mjcf.tip_site: {}/good.xml has no site named 'tap'; did you "
                   "mean 'tip'?",
                   in)},
      {"  file: good.xml\n  fixture_body: plug\n  mating_site: tip\n" + ok,
       "6:17: error: mjcf.fixture_body: 'plug' and the plug body 'plug' are the same body: the "
       "plug and the fixture are separate bodies"},
      {"  file: good.xml\n  fixture_body: world\n" + ok,
       "6:17: error: mjcf.fixture_body: 'world' is MuJoCo's world body; name the fixture's own "
       "body"},
      {"  file: good.xml\n  fixture_body: ghost\n  mating_site: ghost_site\n" + ok,
       fmt::format("6:17: error: mjcf.fixture_body: the fixture body 'ghost' in {}/good.xml has "
                   "no geom that collides",
                   in)},
      {"  file: good.xml\n  depth: 0 mm\n  hole_radius: 2 mm\n",
       "6:10: error: mjcf.depth = 0 m: give the seated tip's depth below the mating site (more "
       "than 0)"},
      {"  file: stl.xml\n" + ok,
       fmt::format("5:9: error: mjcf.file: {0}/stl.xml: not an MJCF model MuJoCo loads (Error: "
                   "could not open STL file '{0}/nope.stl' Object name = m, id = 0, line = 2",
                   in)},
      // Not written: at the section's first field in the file.
      {"  file: huge.xml\n" + ok,
       fmt::format("5:9: error: mjcf.plug_body: {}/huge.xml:6:7: geom #1 of the plug reaches 2 m "
                   "from its site: a part is within 1 m of it",
                   in)},
      {"  file: huge_then_more.xml\n" + ok,
       fmt::format("5:9: error: mjcf.plug_body: {}/huge_then_more.xml:6:7: geom #1 of the plug "
                   "reaches 2 m from its site: a part is within 1 m of it",
                   in)},
      {"  file: nan_size.xml\n" + ok,
       fmt::format("5:9: error: mjcf.file: {}/nan_size.xml:6:33: <geom size=\"nan\">: 'nan' is "
                   "not a finite number",
                   in)},
      {"  file: nan_inertial.xml\n" + ok,
       fmt::format("5:9: error: mjcf.file: {}/nan_inertial.xml:6:22: <inertial pos=\"nan 0 0\">: "
                   "'nan' is not a finite number",
                   in)},
      {"  file: inf_pos.xml\n" + ok,
       fmt::format("5:9: error: mjcf.file: {}/inf_pos.xml:10:29: <site pos=\"0 1e999 0\">: "
                   "'1e999' is not a finite number",
                   in)},
      {"  file: far_included.xml\n" + ok,
       fmt::format("5:9: error: mjcf.plug_body: {}/far.xml:2:3: geom 'far' of the plug reaches "
                   "1e+300 m from its site: a part is within 1 m of it",
                   in)},
      {"  file: joint.xml\n" + ok,
       "5:9: error: mjcf.plug_body: body 'inner' below the plug body 'plug' has a joint "
       "('hinge'): the plug is one rigid piece (only the plug body itself may have one, which "
       "the cell ignores)"},
      {"  file: plane.xml\n" + ok,
       "5:9: error: mjcf.fixture_body: geom 'ground' of the fixture is a plane: a part is made "
       "of boxes, spheres, capsules, cylinders, ellipsoids and meshes (the cell has its own "
       "table)"},
  };
  for (const Case& c : cases) {
    const WorldLoad w = load_part_world(dir, c.section);
    EXPECT_FALSE(w.world) << c.section;
    EXPECT_TRUE(first_error(w).starts_with(at + ":" + c.message)) << first_error(w) << "\nwanted\n"
                                                                  << at << ":" << c.message;
  }
  const WorldLoad good = load_part_world(dir, "  file: good.xml\n" + ok);
  EXPECT_TRUE(good.world) << good.diagnostics.text();
}

// What the model names is checked before MuJoCo opens it: a FIFO as a mesh or an include hung
// `smp validate`, an include of any size bypassed the model's 16 MiB, 100,000 geoms took more
// than a minute inside MuJoCo's loader.
TEST(MjcfPart, WhatTheModelNamesIsCheckedBeforeMuJoCoOpensIt) {
  const auto dir = test_dir();
  const std::string at = (dir / "w.yaml").string(), in = dir.string();
  const std::string ok = "  depth: 5 mm\n  hole_radius: 2 mm\n";
  std::filesystem::remove(dir / "pipe.stl");  // (left by an earlier run)
  std::filesystem::remove(dir / "pipe.xml");
  ASSERT_EQ(::mkfifo((dir / "pipe.stl").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((dir / "pipe.xml").c_str(), 0600), 0);
  write(dir / "mesh_pipe.xml",
        "<mujoco>\n  <compiler meshdir=\"\"/>\n  <asset><mesh name=\"m\" "
        "file=\"pipe.stl\"/></asset>\n"
        "  <worldbody>\n    <body name=\"plug\"><site name=\"tip\"/><geom type=\"mesh\" "
        "mesh=\"m\"/></body>\n  </worldbody>\n</mujoco>\n");
  write(dir / "include_pipe.xml", "<mujoco>\n  <include file=\"pipe.xml\"/>\n</mujoco>\n");
  {  // 17 MiB of spaces: past the model's 16 MiB with the file that includes it
    std::ofstream big(dir / "big.xml");
    big << "<mujoco>" << std::string(17u << 20, ' ') << "</mujoco>\n";
  }
  write(dir / "include_big.xml", "<mujoco>\n  <include file=\"big.xml\"/>\n</mujoco>\n");
  write(dir / "include_absolute.xml",
        "<mujoco>\n  <include file=\"" + (dir / "good.xml").string() + "\"/>\n</mujoco>\n");
  std::string many;
  for (int k = 0; k < 2001; ++k) many += "      <geom type=\"sphere\" size=\"0.001\"/>\n";
  write(dir / "many.xml", small_model(many, ""));
  write(dir / "good.xml", small_model("", ""));
  // What MuJoCo allocates from numbers, not text: a composite's bodies, a texture's texels.
  write(dir / "composite.xml",
        small_model("", "", "    <body name=\"cloth\">\n      <composite type=\"grid\" "
                            "count=\"50 50 1\" spacing=\"0.01\"/>\n    </body>\n"));
  write(dir / "texture.xml",
        "<mujoco>\n  <asset>\n    <texture name=\"t\" type=\"2d\" builtin=\"checker\" "
        "width=\"100000\" height=\"100000\"/>\n  </asset>\n</mujoco>\n");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"mesh_pipe.xml", fmt::format("5:9: error: mjcf.file: {}/pipe.stl: is a pipe, not an MJCF "
                                    "asset",
                                    in)},
      {"include_pipe.xml",
       fmt::format("5:9: error: mjcf.file: {}/pipe.xml: is a pipe, not an MJCF file", in)},
      {"include_big.xml", fmt::format("5:9: error: mjcf.file: {}/big.xml: 17825810 bytes, more "
                                      "than the 16777216 bytes an MJCF file may have",
                                      in)},
      {"include_absolute.xml",
       fmt::format(
           "5:9: error: mjcf.file: {0}/include_absolute.xml: <include file=\"{0}/good.xml\"> "
           "is absolute: MuJoCo 2.2 reads an include from the model's folder",
           in)},
      {"composite.xml",
       fmt::format("5:9: error: mjcf.file: {}/composite.xml:12:37: <composite> asks for 2500 "
                   "bodies, more than the 2000 a part may have",
                   in)},
      {"texture.xml",
       fmt::format("5:9: error: mjcf.file: {}/texture.xml:3:58: <texture> asks for 10000000000 "
                   "texels, more than the 4194304 a part may have",
                   in)},
      {"many.xml", fmt::format("5:9: error: mjcf.file: {}/many.xml has 2003 geoms (with its "
                               "includes), more than the 2000 a part may have",
                               in)},
  };
  for (const auto& [file, message] : cases) {
    const WorldLoad w = load_part_world(dir, "  file: " + file + "\n" + ok);
    EXPECT_FALSE(w.world) << file;
    EXPECT_TRUE(first_error(w).starts_with(at + ":" + message)) << first_error(w) << "\nwanted\n"
                                                                << at << ":" << message;
  }
  EXPECT_TRUE(load_part_world(dir, "  file: good.xml\n" + ok).world);
}

}  // namespace
}  // namespace smp::sim
