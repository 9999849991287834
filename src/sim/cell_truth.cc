// The cell's ground truth: what really happened, which no skill sees.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "smp/sim/cell.h"
#include "smp/sim/mujoco_model.h"

namespace smp::sim {

void Cell::refresh_kinematics() const noexcept {
  // After a step the positions are those of the step's start; recompute them for the state now.
  // The next step recomputes them from qpos first, but mj_kinematics also normalizes the free
  // joint's quaternion in qpos in place, a change in its last bits that a contact can grow into
  // another run: qpos is put back, so that a run whose truth is looked at (a trace) is the run
  // without.
  if (kinematics_fresh_) return;
  std::copy_n(d_->qpos, m_->nq, qpos_kept_.data());
  mj_kinematics(m_, d_);
  std::copy_n(qpos_kept_.data(), m_->nq, d_->qpos);
  kinematics_fresh_ = true;
}

Pose Cell::part_pose() const noexcept {
  refresh_kinematics();
  return Pose(Vec3(d_->site_xpos + 3 * tip_site_), quat_from_xmat(d_->site_xmat + 9 * tip_site_));
}

Vec3 Cell::tip_in_receptacle(const Pose& part) const noexcept {
  const Pose& r = layout_.task_T_receptacle;
  return r.orientation.conjugate() * (part.position - r.position);
}

double Cell::depth_of(const Vec3& tip) const noexcept {
  if (!layout_.geometry.outline.contains(geometry::Vec2(tip.x(), tip.y()))) return 0.0;
  return std::max(0.0, -tip.z());
}

double Cell::tilt_of(const Pose& part) const noexcept {
  const Vec3 axis = part.orientation * Vec3::UnitZ();
  const Vec3 cavity_axis = layout_.task_T_receptacle.orientation * Vec3::UnitZ();
  return std::acos(std::clamp(axis.dot(cavity_axis), -1.0, 1.0));
}

bool Cell::seated_at(double depth, double tilt) const noexcept {
  const TruthConfig& t = config_.truth;
  return depth >= layout_.geometry.depth - t.seated_depth_tolerance &&
         tilt <= t.seated_tilt_tolerance;
}

double Cell::insertion_depth() const noexcept { return depth_of(tip_in_receptacle(part_pose())); }

double Cell::tilt() const noexcept { return tilt_of(part_pose()); }

bool Cell::seated() const noexcept { return seated_at(insertion_depth(), tilt()); }

CellTruth Cell::truth() const noexcept {
  const Pose part = part_pose();
  CellTruth t;
  t.tip = tip_in_receptacle(part);
  t.depth = depth_of(t.tip);
  const Vec3 x_axis =
      layout_.task_T_receptacle.orientation.conjugate() * (part.orientation * Vec3::UnitX());
  t.yaw = std::atan2(x_axis.y(), x_axis.x());
  t.tilt = tilt_of(part);
  t.orientation = layout_.task_T_receptacle.orientation.conjugate() * part.orientation;
  t.seated = seated_at(t.depth, t.tilt);
  return t;
}

Vec3 Cell::contact_force() const noexcept {
  return contact_wrench_task_about(Vec3::Zero()).force();
}

Wrench Cell::contact_wrench() const noexcept {
  const Pose tool = tool_pose();
  return contact_wrench_task_about(tool.position).rotated(tool.rotation().transpose());
}

Wrench Cell::contact_wrench_task_about(const Vec3& point) const noexcept {
  // Contacts and their forces are those of the last step (its start state).
  Wrench sum;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const bool first = m_->geom_bodyid[c.geom1] == plug_body_;
    const bool second = m_->geom_bodyid[c.geom2] == plug_body_;
    if (first == second) continue;
    double f[6];
    mj_contactForce(m_, d_, i, f);
    // In the contact frame (rows: normal from geom1 to geom2, then the two tangents), the force
    // geom1 exerts on geom2.
    Vec3 on_second = Vec3::Zero();
    for (int r = 0; r < 3; ++r)
      on_second += f[r] * Vec3(c.frame[3 * r], c.frame[3 * r + 1], c.frame[3 * r + 2]);
    const Vec3 on_plug = second ? on_second : Vec3(-on_second);
    sum.force() += on_plug;
    sum.torque() += (Vec3(c.pos[0], c.pos[1], c.pos[2]) - point).cross(on_plug);
  }
  return sum;
}

double Cell::penetration() const noexcept {
  double deepest = 0.0;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    if (m_->geom_bodyid[c.geom1] == plug_body_ || m_->geom_bodyid[c.geom2] == plug_body_)
      deepest = std::max(deepest, -c.dist);
  }
  return deepest;
}

int Cell::contacts() const noexcept {
  int n = 0;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    n += m_->geom_bodyid[c.geom1] == plug_body_ || m_->geom_bodyid[c.geom2] == plug_body_;
  }
  return n;
}

Pose Cell::grasp_offset() const noexcept {
  refresh_kinematics();
  const Pose tool_body(Vec3(d_->xpos + 3 * tool_body_),
                       Quat(d_->xquat[4 * tool_body_], d_->xquat[4 * tool_body_ + 1],
                            d_->xquat[4 * tool_body_ + 2], d_->xquat[4 * tool_body_ + 3]));
  const Pose plug(Vec3(d_->xpos + 3 * plug_body_),
                  Quat(d_->xquat[4 * plug_body_], d_->xquat[4 * plug_body_ + 1],
                       d_->xquat[4 * plug_body_ + 2], d_->xquat[4 * plug_body_ + 3]));
  return (tool_body * layout_.sensor_T_grasp).inverse() * plug;
}

Vec6 Cell::grasp_slip() const noexcept {
  Vec6 s = Vec6::Zero();
  if (grasp_qpos_[0] < 0) return s;
  for (int i = 0; i < 6; ++i) s[i] = m_->qpos_spring[grasp_qpos_[i]] - grasp_spring0_[i];
  return s;
}

bool Cell::part_left_gripper() const noexcept {
  return grasp_slip().head<3>().norm() > layout_.geometry.grip_reach;
}

bool Cell::finite() const noexcept {
  for (int i = 0; i < m_->nq; ++i)
    if (!std::isfinite(d_->qpos[i])) return false;
  for (int i = 0; i < m_->nv; ++i)
    if (!std::isfinite(d_->qvel[i]) || !std::isfinite(d_->qacc[i])) return false;
  return true;
}

int Cell::mujoco_warnings() const noexcept {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d_->warning[i].number;
  return n;
}

std::span<const double> Cell::qpos() const noexcept {
  return {d_->qpos, static_cast<std::size_t>(m_->nq)};
}
std::span<const double> Cell::qvel() const noexcept {
  return {d_->qvel, static_cast<std::size_t>(m_->nv)};
}

}  // namespace smp::sim
