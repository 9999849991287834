// The renderer's model and how it is posed from a trace's columns: the same bodies, joints,
// collision geoms and masses as the physics model (the gripper's geoms only look), and the part
// where the cell had it, to 1e-9, from the tool pose as read and the part's true pose alone.
#include "smp/render/cell_scene.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "sim/cell_support.h"
#include "smp/sim/mjcf.h"
#include "smp/sim/mujoco_model.h"

namespace smp::render {
namespace {

using sim::Cell;
using sim::WorldConfig;

double angle_between(const Quat& a, const Quat& b) { return a.angularDistance(b); }

// Pushes the plug down and sideways into the fixture's edge while turning it, so that the
// compliant grasp deflects; after every 50 cycles the scene, posed from the tool pose as read
// and the truth, must hold the part where the cell holds it. Returns the largest grasp
// deflection seen (m), so that the test knows it tested something.
double expect_scene_follows_cell(const WorldConfig& c) {
  Cell cell(c);
  CellScene scene(c);
  double deflection = 0.0;
  int compared = 0;
  int cycle = 0;
  sim::test::run(cell, 2.0, [&](const RobotState& s, bool&) {
    if (cycle++ % 50 == 0) {
      const sim::CellTruth t = cell.truth();
      scene.set_pose(s.task_T_tool, Pose(t.tip, t.orientation));
      const Pose want = cell.part_pose(), got = scene.part_pose();
      EXPECT_LT((got.position - want.position).norm(), 1e-9) << "t = " << cell.time();
      EXPECT_LT(angle_between(got.orientation, want.orientation), 1e-9) << "t = " << cell.time();
      deflection = std::max(deflection, cell.grasp_offset().position.norm());
      ++compared;
    }
    const Twist v = sim::test::task_velocity(s, Vec3(0.002, 0.0, -0.004));  // m/s
    return Twist(v.linear(), Vec3(0.02, -0.03, 0.01));                      // rad/s
  });
  EXPECT_GE(compared, 39);
  return deflection;
}

WorldConfig off_the_edge() {
  WorldConfig c;
  c.start.position = Vec3(0.004, 0.002, 0.003);  // m: 3 mm above the face, off the hole
  return c;
}

TEST(CellScene, HoldsThePartWhereTheCellHadItThroughADeflectedGrasp) {
  const double deflection = expect_scene_follows_cell(off_the_edge());
  EXPECT_GT(deflection, 1e-5);  // m: the springs did deflect
}

TEST(CellScene, HoldsThePartWhereTheCellHadItWithARigidGrasp) {
  WorldConfig c = off_the_edge();
  c.grasp.kind = sim::GraspKind::kRigid;
  expect_scene_follows_cell(c);
}

TEST(CellScene, TheRenderingModelIsThePhysicsModelPlusGeomsThatOnlyLook) {
  const WorldConfig c;
  const sim::CellLayout l = sim::make_layout(c);
  const sim::MjModelPtr physics = sim::compile_mjcf(sim::make_mjcf(c, l));
  const CellScene scene(c);
  const mjModel* a = physics.get();
  const mjModel* b = scene.model();
  ASSERT_EQ(a->nbody, b->nbody);
  ASSERT_EQ(a->njnt, b->njnt);
  EXPECT_EQ(a->nq, b->nq);
  EXPECT_EQ(a->neq, b->neq);
  for (int i = 0; i < a->nbody; ++i) {
    EXPECT_EQ(a->body_mass[i], b->body_mass[i]) << "body " << i;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a->body_inertia[3 * i + k], b->body_inertia[3 * i + k]);
  }
  int colliding = 0, visual = 0;
  for (int g = 0; g < b->ngeom; ++g) {
    if (b->geom_contype[g] != 0 || b->geom_conaffinity[g] != 0) {
      ++colliding;
    } else {
      ++visual;
      EXPECT_EQ(b->geom_group[g], 1);
    }
  }
  int physics_colliding = 0;
  for (int g = 0; g < a->ngeom; ++g)
    physics_colliding += a->geom_contype[g] != 0 || a->geom_conaffinity[g] != 0;
  EXPECT_EQ(colliding, physics_colliding);
  EXPECT_EQ(colliding, a->ngeom);                // the physics model has no geom that only looks
  EXPECT_GE(visual, 5);                          // flange, sensor, two jaws, palm (and the wrist)
  EXPECT_GT(scene.fixture_half_extent(), 0.01);  // m: a DE-9 receptacle is ~31 mm long
}

}  // namespace
}  // namespace smp::render
