// The pegs' geometry in MuJoCo with the cell's contact settings (world_config.h PhysicsConfig
// defaults, written as mjcf.cc writes them): free play against the closed form, no passing
// through a wall at 0.02 mm clearance, straight insertions that seat, and the cost of a step.
// The fixture is fixed; the peg stays upright on three slide joints (along a push direction u,
// across it v, and z), each driven by a force-limited position actuator.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "smp/geometry/peg_geometry.h"
#include "smp/sim/mjcf_part.h"
#include "smp/sim/shape_mjcf.h"

namespace smp::sim {
namespace {

constexpr double kTimestep = 0.25e-3;  // s, the cell's physics step
constexpr double kPegMass = 0.03;      // kg, PartConfig's default

// Text of numbers for MJCF, each read back to the same double.
std::string str(double x) {
  std::ostringstream o;
  o << std::setprecision(17) << x;
  return o.str();
}
std::string str(const Vec3& v) { return str(v.x()) + " " + str(v.y()) + " " + str(v.z()); }

// One axis of the peg's drive: a position actuator (N/m) limited to `force` (N), and the joint's
// damping (N s/m).
struct Axis {
  double kp = 1e4;
  double force = 20.0;
  double damping = 20.0;
};

struct Drive {
  double yaw = 0.0;  // rad, of u from the fixture's x axis
  Axis u, v, z;
  bool v_locked = false;  // no v joint: the peg moves along u and z only
};

// m, fixture frame: the mating face's centre at the origin, the table at -mating_face_height.
class PegSim {
 public:
  PegSim(const geometry::PartGeometry& g, const Vec3& tip_start, const Drive& drive)
      : start_(tip_start),
        u_(std::cos(drive.yaw), std::sin(drive.yaw), 0.0),
        v_dir_(-std::sin(drive.yaw), std::cos(drive.yaw), 0.0),
        lift_(0, 0, g.mating_face_height),
        v_(drive.v_locked ? -1 : 1),
        z_(drive.v_locked ? 1 : 2) {
    const std::string xml = mjcf(g, drive);
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), "peg.xml", static_cast<int>(xml.size())) != 0) return;
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "peg.xml")], xml.data(), xml.size());
    char error[1000] = "";
    m_ = mj_loadXML("peg.xml", vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    error_ = error;
    if (m_ == nullptr) return;
    d_ = mj_makeData(m_);
    mj_forward(m_, d_);
    hold(tip_start);
  }
  ~PegSim() {
    if (d_ != nullptr) mj_deleteData(d_);
    if (m_ != nullptr) mj_deleteModel(m_);
  }
  PegSim(const PegSim&) = delete;
  PegSim& operator=(const PegSim&) = delete;

  bool loaded() const { return d_ != nullptr; }
  const std::string& error() const { return error_; }
  int fixture_geoms() const { return m_->ngeom - 1 - plug_geoms_; }  // less the table's

  // The actuators' targets: the tip's position (m, fixture frame).
  void hold(const Vec3& tip) {
    const Vec3 q = tip - start_;
    d_->ctrl[0] = q.dot(u_);
    if (v_ > 0) d_->ctrl[v_] = q.dot(v_dir_);
    d_->ctrl[z_] = q.z();
  }
  void set_velocity(const Vec3& v) {  // m/s, fixture frame
    d_->qvel[0] = v.dot(u_);
    if (v_ > 0) d_->qvel[v_] = v.dot(v_dir_);
    d_->qvel[z_] = v.z();
  }
  void step() { mj_step(m_, d_); }
  Vec3 tip() const { return start_ + displacement(d_->qpos); }
  Vec3 tip_velocity() const { return displacement(d_->qvel); }
  double along_u() const { return d_->qpos[0]; }  // m, from the start
  int contacts() const { return d_->ncon; }
  // m, the deepest any contact goes in (0: none)
  double penetration() const {
    double p = 0.0;
    for (int i = 0; i < d_->ncon; ++i) p = std::max(p, -d_->contact[i].dist);
    return p;
  }

 private:
  std::string mjcf(const geometry::PartGeometry& g, const Drive& drive) {
    std::string assets, fixture, plug;
    for (const geometry::Shape& s : g.fixture) {
      assets += "    " + mjcf_mesh_asset(s, "fixture_") + "\n";
      fixture += "      " + mjcf_geom(s, "fixture_", Vec3::Zero(), {2, 1}) + "\n";
    }
    for (const geometry::Shape& s : g.plug) {
      assets += "    " + mjcf_mesh_asset(s, "plug_") + "\n";
      plug += "      " + mjcf_geom(s, "plug_", Vec3::Zero(), {1, 2}) + "\n";
    }
    plug_geoms_ = static_cast<int>(g.plug.size());
    const Vec3 b = g.inertia_box, b2 = b.cwiseProduct(b);
    const Vec3 inertia = kPegMass / 12.0 * Vec3(b2.y() + b2.z(), b2.x() + b2.z(), b2.x() + b2.y());
    auto joint = [](const std::string& name, const Vec3& dir, const Axis& x) {
      return "      <joint name=\"" + name + "\" type=\"slide\" axis=\"" + str(dir) +
             "\" damping=\"" + str(x.damping) + "\"/>\n";
    };
    auto actuator = [](const std::string& name, const Axis& x) {
      return "    <position joint=\"" + name + "\" kp=\"" + str(x.kp) +
             "\" forcelimited=\"true\" forcerange=\"" + str(-x.force) + " " + str(x.force) +
             "\"/>\n";
    };
    return "<mujoco model=\"peg_physics\">\n"
           "  <compiler angle=\"radian\"/>\n"
           "  <option timestep=\"" +
           str(kTimestep) +
           "\" gravity=\"0 0 -9.81\" integrator=\"Euler\" cone=\"elliptic\" solver=\"Newton\" "
           "iterations=\"20\" tolerance=\"1e-10\" noslip_iterations=\"0\" mpr_tolerance=\"" +
           str(kConvexCollisionTolerance) +
           "\"/>\n"
           "  <size njmax=\"1500\" nconmax=\"500\"/>\n"
           "  <default>\n    <geom condim=\"3\" friction=\"0.3 0.005 0.0001\" margin=\"0\" "
           "gap=\"0\" solimp=\"0.95 0.99 0.0001 0.5 2\" solref=\"" +
           str(2.0 * kTimestep) +
           " 1\" contype=\"0\" conaffinity=\"0\"/>\n  </default>\n"
           "  <asset>\n" +
           assets +
           "  </asset>\n"
           "  <worldbody>\n"
           "    <geom name=\"table\" type=\"plane\" size=\"1 1 0.01\" contype=\"2\" "
           "conaffinity=\"1\"/>\n"
           "    <body name=\"fixture\" pos=\"" +
           str(lift_) + "\">\n" + fixture +
           "    </body>\n"
           "    <body name=\"plug\" pos=\"" +
           str(Vec3(start_ + lift_)) + "\">\n" + joint("u", u_, drive.u) +
           (drive.v_locked ? "" : joint("v", v_dir_, drive.v)) +
           joint("z", Vec3::UnitZ(), drive.z) + "      <inertial pos=\"" + str(g.grasp_point) +
           "\" mass=\"" + str(kPegMass) + "\" diaginertia=\"" + str(inertia) + "\"/>\n" + plug +
           "    </body>\n  </worldbody>\n"
           "  <actuator>\n" +
           actuator("u", drive.u) + (drive.v_locked ? "" : actuator("v", drive.v)) +
           actuator("z", drive.z) + "  </actuator>\n</mujoco>\n";
  }

  // m (or m/s), fixture frame, from joint positions (velocities) q
  Vec3 displacement(const double* q) const {
    return q[0] * u_ + (v_ > 0 ? q[v_] : 0.0) * v_dir_ + q[z_] * Vec3::UnitZ();
  }

  Vec3 start_, u_, v_dir_, lift_;
  int v_, z_;  // joint (and actuator) indices of v (-1: locked) and z
  int plug_geoms_ = 0;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::string error_;
};

geometry::RoundPegConfig round_peg(double clearance) {
  geometry::RoundPegConfig c;  // 10 mm, 10 mm deep, 0.5 mm x 45 deg hole chamfer
  c.clearance = clearance;
  return c;
}

// The axis's excess (m) over the free play's polygon: max over the round hole's faces of
// n_i . p less clearance / 2 (> 0: past resting on a wall).
double round_excess(const geometry::RoundPegConfig& c, const geometry::Vec2& p) {
  const int n = geometry::round_hole_wall_count(0.5 * (c.diameter + c.clearance), c.clearance);
  double most = -1.0;
  for (int i = 0; i < n; ++i)
    most = std::max(most,
                    p.dot(geometry::Vec2(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n))));
  return most - 0.5 * c.clearance;
}

// Free play along `yaw`: the peg held at mid-depth, pushed gently (0.5 N) onto the wall one way,
// then the other; its travel between the two rests (m).
double measured_free_play(const geometry::PartGeometry& g, double yaw) {
  Drive drive;
  drive.yaw = yaw;
  drive.u = {1e4, 0.5, 5.0};  // saturated: a constant 0.5 N along u
  drive.v_locked = true;      // travel along u only, by the definition of the free play
  drive.z = {2e4, 20.0, 50.0};
  PegSim sim(g, Vec3(0, 0, -0.5 * g.depth), drive);
  EXPECT_TRUE(sim.loaded()) << sim.error();
  if (!sim.loaded()) return 0.0;
  double rest[2];
  for (int side = 0; side < 2; ++side) {
    sim.hold(Vec3(0, 0, -0.5 * g.depth) +
             (side == 0 ? 1e-3 : -1e-3) * Vec3(std::cos(yaw), std::sin(yaw), 0));
    for (int k = 0; k < 800; ++k) sim.step();  // 0.2 s
    EXPECT_LT(sim.tip_velocity().norm(), 1e-4) << "at rest";
    EXPECT_GT(sim.contacts(), 0) << "on the wall";
    rest[side] = sim.along_u();
  }
  return rest[0] - rest[1];
}

// Tolerance of the measured free play: each rest sinks into the wall by the contact's softness
// (solimp 0.95 at the surface, 0.1 mm impedance width, time constant 0.5 ms); at 0.5 N on the
// 0.03 kg peg that measures 0.04 to 0.09 um per wall (0.07 to 0.17 um over the closed form across
// both). 1 um, a fiftieth of the clearance, covers that with room and still fails a hole built
// a tenth of the clearance too wide or too narrow.
constexpr double kFreePlayTolerance = 1e-6;  // m

TEST(PegPhysics, RoundFreePlayMatchesTheClosedForm) {
  const geometry::RoundPegConfig c = round_peg(0.05e-3);
  const geometry::PartGeometry g = geometry::make_round_peg_geometry(geometry::PartConfig{}, c);
  const int n = geometry::round_hole_wall_count(0.5 * (c.diameter + c.clearance), c.clearance);
  for (double yaw : {0.0, M_PI / n, 0.5 * M_PI / n, 1.0, 2.5}) {
    const double measured = measured_free_play(g, yaw),
                 expected = geometry::round_peg_free_play(c, yaw);
    std::cout << "round free play at " << yaw << " rad: " << measured * 1e6 << " um, closed form "
              << expected * 1e6 << " um\n";
    EXPECT_NEAR(measured, expected, kFreePlayTolerance) << yaw;
    EXPECT_GE(measured, expected - 0.1e-6) << "the walls only give, never stand in";
  }
}

TEST(PegPhysics, RectFreePlayMatchesTheClosedFormAcrossFacesAndCorners) {
  geometry::RectPegConfig c;
  c.clearance = 0.05e-3;
  const geometry::PartGeometry g = geometry::make_rect_peg_geometry(geometry::PartConfig{}, c);
  for (double yaw : {0.0, 0.5 * M_PI, 0.25 * M_PI, std::atan(0.5)}) {
    const double measured = measured_free_play(g, yaw),
                 expected = geometry::rect_peg_free_play(c, yaw);
    std::cout << "rect free play at " << yaw << " rad: " << measured * 1e6 << " um, closed form "
              << expected * 1e6 << " um\n";
    EXPECT_NEAR(measured, expected, kFreePlayTolerance) << yaw;
  }
}

// The user's own part, worlds/parts/hex_peg.xml: a hexagonal shaft 10 mm across flats in a bore
// 0.05 mm wider, both with flats facing x at 0, 60, 120 deg.
geometry::PartGeometry hex_part() {
  geometry::MjcfPartConfig c;
  c.file = std::string(SMP_SOURCE_DIR) + "/worlds/parts/hex_peg.xml";
  c.plug_body = "hex_shaft";
  c.fixture_body = "hex_bore";
  c.mating_site = "mouth";
  c.depth = 10e-3;
  c.hole_radius = 5e-3;
  return make_mjcf_part_geometry(c);
}

// Closed form: the shaft's centre moves in a hexagon of apothem clearance / 2 (a hexagon inside
// a like one turned the same way), so along `yaw` the travel is the clearance over the cosine of
// yaw's angle to the nearest flat's normal.
double hex_free_play(double clearance, double yaw) {
  const double sector = M_PI / 3.0;
  const double off = yaw - sector * std::round(yaw / sector);
  return clearance / std::cos(off);
}

TEST(MjcfPartPhysics, HexFreePlayMatchesTheClosedFormAcrossFlatsAndCorners) {
  const geometry::PartGeometry g = hex_part();
  for (double yaw : {0.0, M_PI / 6, M_PI / 12, M_PI / 3, 2.0}) {
    const double measured = measured_free_play(g, yaw), expected = hex_free_play(0.05e-3, yaw);
    std::cout << "hex free play at " << yaw << " rad: " << measured * 1e6 << " um, closed form "
              << expected * 1e6 << " um\n";
    EXPECT_NEAR(measured, expected, kFreePlayTolerance) << yaw;
  }
}

// 10 mm peg, 0.02 mm clearance: thrown at the wall at 20 mm/s with a 20 N push while going down
// at 10 mm/s to the floor, and pressed there: the axis never leaves the free play by more than
// the contacts' penetration, which stays below 0.05 mm.
TEST(PegPhysics, TightRoundPegPushedSidewaysAndDownNeverLeavesTheHole) {
  const geometry::RoundPegConfig c = round_peg(0.02e-3);
  const geometry::PartGeometry g = geometry::make_round_peg_geometry(geometry::PartConfig{}, c);
  const int n = geometry::round_hole_wall_count(0.5 * (c.diameter + c.clearance), c.clearance);
  for (double yaw : {0.0, M_PI / n, 0.7}) {
    Drive drive;
    drive.yaw = yaw;
    drive.u = {2e5, 20.0, 1.0};
    drive.v = {1e4, 20.0, 20.0};
    drive.z = {2e4, 20.0, 20.0};
    const Vec3 start(0, 0, -1e-3), u(std::cos(yaw), std::sin(yaw), 0);
    PegSim sim(g, start, drive);
    ASSERT_TRUE(sim.loaded()) << sim.error();
    sim.set_velocity(20e-3 * u - 10e-3 * Vec3::UnitZ());
    double excess = -1.0, penetration = 0.0;
    const int steps = 4400;  // 1.1 s: 0.9 s down to the floor, then pressed on it
    for (int k = 0; k < steps; ++k) {
      const double t = k * kTimestep;
      sim.hold(start + std::min(20e-3 * t, 2e-3) * u -
               std::min(10e-3 * t, c.depth) * Vec3::UnitZ());
      sim.step();
      const Vec3 p = sim.tip();
      excess = std::max(excess, round_excess(c, geometry::Vec2(p.x(), p.y())));
      penetration = std::max(penetration, sim.penetration());
    }
    std::cout << "0.02 mm clearance, push at " << yaw << " rad: axis past the free play by at most "
              << excess * 1e6 << " um, deepest contact " << penetration * 1e6 << " um\n";
    EXPECT_LT(penetration, 0.05e-3);
    EXPECT_LE(excess, penetration + 0.1e-6) << "past the wall by more than the contact's give";
    EXPECT_GT(excess, 0.0) << "it did rest on the wall, pushed";
    EXPECT_NEAR(sim.tip().z(), -c.depth, 0.05e-3) << "down to the floor";
  }
}

enum class Part { kRound, kRect, kHex };  // the hex: the user's MJCF part, blind only

struct Insertion {
  const char* name;
  Part part;
  bool through;
  geometry::Vec2
      offset;  // m, of the start (and of the lateral actuators' target) from the hole's axis
};

class StraightInsertion : public ::testing::TestWithParam<Insertion> {};

// Upright, down at 10 mm/s, laterally compliant (1000 N/m about the start's xy): the 0.5 mm x
// 45 deg chamfer takes a 0.3 mm offset in; the tip reaches the seated depth.
TEST_P(StraightInsertion, ReachesTheSeatedDepth) {
  const Insertion& in = GetParam();
  const double clearance = 0.05e-3;  // every part here: total, across a face or a flat
  geometry::PartGeometry g;
  if (in.part == Part::kRect) {
    geometry::RectPegConfig c;
    c.through = in.through;
    g = geometry::make_rect_peg_geometry(geometry::PartConfig{}, c);
  } else if (in.part == Part::kRound) {
    geometry::RoundPegConfig c = round_peg(clearance);
    c.through = in.through;
    g = geometry::make_round_peg_geometry(geometry::PartConfig{}, c);
  } else {
    g = hex_part();
  }
  Drive drive;
  drive.u = drive.v = {1000.0, 20.0, 11.0};
  drive.z = {2e4, 20.0, 50.0};
  const Vec3 start(in.offset.x(), in.offset.y(), 1e-3);
  PegSim sim(g, start, drive);
  ASSERT_TRUE(sim.loaded()) << sim.error();
  // Through: the target stops 0.5 mm past flush, blind: 1 mm into the floor (20 N on it).
  const double end = g.depth + (in.through ? 0.5e-3 : 1e-3);
  double deepest = 0.0;
  for (int k = 0; k < 5200; ++k) {  // 1.3 s
    const double t = k * kTimestep;
    sim.hold(start - std::min(10e-3 * t, start.z() + end) * Vec3::UnitZ());
    sim.step();
    deepest = std::max(deepest, -sim.tip().z());
  }
  const Vec3 tip = sim.tip();
  EXPECT_TRUE(g.outline.contains(geometry::Vec2(tip.x(), tip.y())));
  if (in.through) {
    EXPECT_GE(-tip.z(), g.depth) << "through, to flush and past";
    EXPECT_NEAR(-tip.z(), end, 0.05e-3);
  } else {
    EXPECT_NEAR(-tip.z(), g.depth, 0.05e-3) << "on the floor";
    EXPECT_LT(deepest, g.depth + 0.05e-3);
  }
  EXPECT_LT(geometry::Vec2(tip.x(), tip.y()).norm(), clearance)
      << "in the hole, the chamfer moved it";
}

INSTANTIATE_TEST_SUITE_P(
    Pegs, StraightInsertion,
    ::testing::Values(
        Insertion{"round_on_axis", Part::kRound, false, geometry::Vec2(0, 0)},
        Insertion{"round_off_axis", Part::kRound, false, geometry::Vec2(0.3e-3, 0)},
        Insertion{"round_off_axis_diagonal", Part::kRound, false, geometry::Vec2(-0.2e-3, 0.22e-3)},
        Insertion{"round_through", Part::kRound, true, geometry::Vec2(0, 0.3e-3)},
        Insertion{"rect_on_axis", Part::kRect, false, geometry::Vec2(0, 0)},
        Insertion{"rect_off_axis", Part::kRect, false, geometry::Vec2(0, -0.3e-3)},
        Insertion{"rect_off_axis_corner", Part::kRect, false, geometry::Vec2(0.25e-3, 0.25e-3)},
        // The user's own part from MJCF, across a flat and toward a corner.
        Insertion{"hex_mjcf_on_axis", Part::kHex, false, geometry::Vec2(0, 0)},
        Insertion{"hex_mjcf_off_axis", Part::kHex, false, geometry::Vec2(0.3e-3, 0)},
        Insertion{"hex_mjcf_off_axis_corner", Part::kHex, false, geometry::Vec2(0.15e-3, 0.26e-3)}),
    [](const ::testing::TestParamInfo<Insertion>& i) { return std::string(i.param.name); });

// The cost: physics steps per second of wall time, the round peg inside its hole pressed on the
// wall (every sector a collision pair to test).
TEST(PegPhysics, StepsPerSecondInsideTheRoundHole) {
  for (double clearance : {0.05e-3, 0.02e-3}) {
    const geometry::PartGeometry g =
        geometry::make_round_peg_geometry(geometry::PartConfig{}, round_peg(clearance));
    Drive drive;
    drive.u = {1e4, 2.0, 5.0};
    drive.z = {2e4, 20.0, 50.0};
    const Vec3 start(0, 0, -5e-3);
    PegSim sim(g, start, drive);
    ASSERT_TRUE(sim.loaded()) << sim.error();
    sim.hold(start + Vec3(1e-3, 0, 0));
    for (int k = 0; k < 400; ++k) sim.step();
    ASSERT_GT(sim.contacts(), 0);
    const int steps = 4000;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) sim.step();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << clearance * 1e3 << " mm clearance, " << sim.fixture_geoms()
              << " fixture geoms: " << steps / s << " steps/s\n";
    RecordProperty(
        "steps_per_second_" + std::to_string(static_cast<int>(clearance * 1e6 + 0.5)) + "um",
        static_cast<int>(steps / s));
    EXPECT_GT(sim.contacts(), 0) << "still on the wall";
    EXPECT_NEAR(sim.tip().x(), 0.5 * clearance, 1e-6);
  }
}

}  // namespace
}  // namespace smp::sim
