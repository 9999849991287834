#include "smp/render/cell_scene.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace smp::render {
namespace {

// The scene poses a free flange from the trace's tool pose: an arm world is pictured as its
// tool alone (the trace has no joint angles).
sim::WorldConfig with_free_flange(sim::WorldConfig w) {
  w.robot = sim::RobotKind::kCartesianServo;
  return w;
}

}  // namespace

CellScene::CellScene(const sim::WorldConfig& world)
    : world_(with_free_flange(world)),
      layout_(sim::make_layout(world)),
      model_(sim::compile_mjcf(sim::make_mjcf(world_, layout_, sim::MjcfPurpose::kRendering))),
      data_(sim::make_data(model_.get())) {
  const mjModel* m = model_.get();
  flange_qpos_ = m->jnt_qposadr[sim::id_of(m, mjOBJ_JOINT, sim::mjcf_names::kFlange)];
  if (world_.grasp.kind == sim::GraspKind::kCompliant) {
    for (int i = 0; i < 6; ++i)
      grasp_qpos_[i] = m->jnt_qposadr[sim::id_of(m, mjOBJ_JOINT, sim::mjcf_names::kGraspJoints[i])];
  }
  plug_body_ = sim::id_of(m, mjOBJ_BODY, sim::mjcf_names::kPlug);
  receptacle_body_ = sim::id_of(m, mjOBJ_BODY, "receptacle");
  tip_site_ = sim::id_of(m, mjOBJ_SITE, sim::mjcf_names::kPlugTip);
  for (int axis = 0; axis < 2; ++axis) {
    const Vec3 d = Vec3::Unit(axis);
    half_extent_ = std::max({half_extent_, geometry::support(layout_.geometry.fixture, d),
                             geometry::support(layout_.geometry.fixture, -d)});
  }
  mj_kinematics(m, data_.get());  // as built: the start pose, the part as grasped
}

void CellScene::set_pose(const Pose& task_T_tool, const Pose& receptacle_T_part) noexcept {
  mjData* d = data_.get();
  const Pose flange = task_T_tool * layout_.flange_T_tool.inverse();
  double* q = d->qpos + flange_qpos_;
  for (int i = 0; i < 3; ++i) q[i] = flange.position[i];
  q[3] = flange.orientation.w();
  q[4] = flange.orientation.x();
  q[5] = flange.orientation.y();
  q[6] = flange.orientation.z();
  if (grasp_qpos_[0] >= 0) {
    // The plug body (origin at the jaws' centre when as grasped) in the jaws' frame: three
    // slides along the jaws' x, y, z, then hinges about x, y, z in turn (mjcf.h).
    const Pose jaws = flange * layout_.flange_T_sensor * layout_.sensor_T_grasp;
    const Pose plug =
        layout_.task_T_receptacle * receptacle_T_part * layout_.grasp_T_tool.inverse();
    const Pose jaws_T_plug = jaws.inverse() * plug;
    // R = Rx(a) Ry(b) Rz(c): R02 = sin b, R12 = -sin a cos b, R22 = cos a cos b,
    // R01 = -cos b sin c, R00 = cos b cos c.
    const Mat3 R = jaws_T_plug.rotation();
    const double angles[3] = {std::atan2(-R(1, 2), R(2, 2)),
                              std::asin(std::clamp(R(0, 2), -1.0, 1.0)),
                              std::atan2(-R(0, 1), R(0, 0))};
    for (int i = 0; i < 3; ++i) {
      d->qpos[grasp_qpos_[i]] = jaws_T_plug.position[i];
      d->qpos[grasp_qpos_[3 + i]] = angles[i];
    }
  }
  mj_kinematics(model_.get(), d);
}

Pose CellScene::part_pose() const noexcept {
  const mjData* d = data_.get();
  return Pose(Vec3(d->site_xpos + 3 * tip_site_),
              sim::quat_from_xmat(d->site_xmat + 9 * tip_site_));
}

}  // namespace smp::render
