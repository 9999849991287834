// The cell's robot side: loading the model, the servo, the physics steps, the sensor's samples.
#include "smp/sim/cell.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "site_wrench.h"
#include "smp/sim/arm_model.h"
#include "smp/sim/arm_servo.h"
#include "smp/sim/data_pool.h"
#include "smp/sim/friction_hold.h"
#include "smp/sim/model_cache.h"
#include "smp/sim/mujoco_model.h"

namespace smp::sim {
namespace {

// N, the contacts' friction over the last stroke (a D-sub's pins; none for other parts).
double pin_force_limit(const WorldConfig& c, const geometry::PartGeometry& g) {
  return c.part.kind == geometry::PartKind::kDsub ? c.dsub.pin_force_per_contact * g.contacts : 0.0;
}

}  // namespace

Cell::Cell(const WorldConfig& config, ModelCache* models)
    : config_(config),
      layout_(make_layout(config)),
      tool_T_flange_(layout_.flange_T_tool.inverse()),
      timestep_(config.physics.timestep),
      servo_(config.servo, layout_.task_T_tool_start),
      delay_(config.servo.dead_time, config.physics.timestep),
      delayed_(config.servo.dead_time > 0.0),
      arm_(has_arm(config.robot) ? std::make_unique<ArmServo>(config_, layout_) : nullptr),
      sensor_(config.sensor, config.seed),
      pin_(pin_force_limit(config, layout_.geometry), config.dsub.pin_friction_stiffness) {
  MjModelPtr model =
      models ? models->model(config_, layout_) : compile_mjcf(make_mjcf(config_, layout_));
  // In a sweep (a cache given), the data this worker's last trial gave back (data_pool.h).
  MjDataPtr data = models ? pooled_data(model.get()) : make_data(model.get());
  pooled_ = models != nullptr;
  m_ = model.release();
  d_ = data.release();
  try {
    qpos_kept_.resize(static_cast<std::size_t>(m_->nq));
    flange_body_ = id_of(m_, mjOBJ_BODY, mjcf_names::kFlange);
    tool_body_ = id_of(m_, mjOBJ_BODY, mjcf_names::kTool);
    plug_body_ = id_of(m_, mjOBJ_BODY, mjcf_names::kPlug);
    if (arm_) {
      arm_->attach(m_, d_);
    } else {
      mocap_ = m_->body_mocapid[id_of(m_, mjOBJ_BODY, mjcf_names::kTarget)];
      const int free = id_of(m_, mjOBJ_JOINT, mjcf_names::kFlange);
      flange_qpos_ = m_->jnt_qposadr[free];
      flange_dof_ = m_->jnt_dofadr[free];
    }
    site_ = id_of(m_, mjOBJ_SITE, mjcf_names::kSensorSite);
    tip_site_ = id_of(m_, mjOBJ_SITE, mjcf_names::kPlugTip);
    if (config_.grasp.kind == GraspKind::kCompliant) {
      for (int i = 0; i < 6; ++i) {
        grasp_qpos_[i] = m_->jnt_qposadr[id_of(m_, mjOBJ_JOINT, mjcf_names::kGraspJoints[i])];
        grasp_spring0_[i] = m_->qpos_spring[grasp_qpos_[i]];
      }
    }
  } catch (...) {
    mj_deleteData(d_);
    mj_deleteModel(m_);
    throw;
  }
  // The servo carries its own flange: its controller cancels the flange's weight (not the
  // tool's, which the sensor must see). The arm's joint servos carry theirs (ArmServo).
  if (!arm_)
    d_->xfrc_applied[6 * flange_body_ + 2] = config_.servo.flange_mass * config_.physics.gravity;
  mj_forward(m_, d_);
  tool_mass_ = m_->body_subtreemass[tool_body_];
  const Pose tool = tool_pose();
  tool_com_ =
      tool.orientation.conjugate() * (Vec3(d_->subtree_com + 3 * tool_body_) - tool.position);
  measure_wrench();
  sensor_.sample(wrench_, 0.0, 0.0);
}

Cell::~Cell() {
  if (pooled_) {
    give_back(MjDataPtr(d_), m_);
  } else {
    mj_deleteData(d_);
  }
  mj_deleteModel(m_);
}

Pose Cell::flange_pose() const noexcept {
  if (arm_) return arm_->flange_pose(d_);
  const double* q = d_->qpos + flange_qpos_;
  return Pose(Vec3(q[0], q[1], q[2]), Quat(q[3], q[4], q[5], q[6]));
}

void Cell::read(RobotState& state) noexcept {
  state.t = time();
  state.wrench = sensor_.latest();
  if (arm_) {
    arm_->read(d_, state);
    return;
  }
  state.joints.count = 0;  // the ideal servo has no joints to report
  const Pose flange = flange_pose();
  state.task_T_tool = flange * layout_.flange_T_tool;
  // Free joint: linear velocity of the flange's origin in the world, angular in the flange frame
  // (= the tool frame's axes).
  const double* v = d_->qvel + flange_dof_;
  const Vec3 w(v[3], v[4], v[5]);
  const Vec3 v_flange = flange.orientation.conjugate() * Vec3(v[0], v[1], v[2]);
  state.twist = Twist(Vec3(v_flange + w.cross(layout_.flange_T_tool.position)), w);
}

void Cell::write(const Twist& v_ref_tool) noexcept {
  if (delayed_) {
    delay_.push(time(), v_ref_tool);
  } else {
    servo_.set_reference(v_ref_tool);
  }
}

void Cell::advance(double dt) noexcept {
  const long n = std::max(1L, std::lround(dt / timestep_));
  for (long i = 0; i < n; ++i) step_physics();
  kinematics_fresh_ = false;
}

template <class F>
void Cell::mujoco(F&& f) noexcept {
  if (!profiling_) {
    f();
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  f();
  profile_.mujoco_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Cell::step_physics() noexcept {
  profile_.steps += profiling_;
  if (delayed_) servo_.set_reference(delay_.due(time()));
  if (halted()) servo_.set_reference(Twist::Zero());  // halted: whatever was written
  servo_.step(timestep_);
  if (arm_) {
    arm_->step(servo_.commanded(), timestep_);
  } else {
    const Pose target = servo_.pose() * tool_T_flange_;
    double* p = d_->mocap_pos + 3 * mocap_;
    double* q = d_->mocap_quat + 4 * mocap_;
    p[0] = target.position.x(), p[1] = target.position.y(), p[2] = target.position.z();
    q[0] = target.orientation.w(), q[1] = target.orientation.x();
    q[2] = target.orientation.y(), q[3] = target.orientation.z();
  }

  mujoco([&] { mj_step1(m_, d_); });  // positions and velocities of the state now
  apply_pin_friction();
  if (arm_) arm_->apply(m_, d_);  // joint torques of the state now (its bias forces)
  const double t = static_cast<double>(steps_) * timestep_;
  const double t_next = static_cast<double>(steps_ + 1) * timestep_;
  if (sensor_.due(t_next)) {
    // mj_step2 with the sensor read in between: forces of the state now, the wrench (before the
    // integration changes the velocities it depends on), then the integration.
    mujoco([&] {
      mj_fwdActuation(m_, d_);
      mj_fwdAcceleration(m_, d_);
      mj_fwdConstraint(m_, d_);
    });
    measure_wrench();
    mujoco([&] {
      mj_checkAcc(m_, d_);
      mj_Euler(m_, d_);
    });
    sensor_.sample(wrench_, t, t_next);
  } else {
    mujoco([&] { mj_step2(m_, d_); });
  }
  ++steps_;
  apply_friction_hold();
}

void Cell::apply_pin_friction() noexcept {
  const Pose& r = layout_.task_T_receptacle;
  const Vec3 tip = r.orientation.conjugate() * (Vec3(d_->site_xpos + 3 * tip_site_) - r.position);
  const bool inside = layout_.geometry.outline.contains(geometry::Vec2(tip.x(), tip.y()));
  const bool engaged =
      inside && -tip.z() >= layout_.geometry.depth - config_.dsub.pin_engagement_length;
  const Vec3 f = r.orientation * Vec3(0.0, 0.0, pin_.update(tip.z(), engaged));
  double* x = d_->xfrc_applied + 6 * plug_body_;  // at the plug's centre of mass
  x[0] = f.x(), x[1] = f.y(), x[2] = f.z();
}

void Cell::apply_friction_hold() noexcept {
  if (grasp_qpos_[0] < 0) return;
  const GraspConfig& g = config_.grasp;
  for (int group = 0; group < 2; ++group) {  // the slides, then the hinges
    const int* adr = grasp_qpos_ + 3 * group;
    Vec3 deflection;
    for (int a = 0; a < 3; ++a) deflection[a] = d_->qpos[adr[a]] - m_->qpos_spring[adr[a]];
    const Vec3 kept = group == 0 ? hold_deflection(deflection, g.linear_stiffness, g.slip_force)
                                 : hold_deflection(deflection, g.angular_stiffness, g.slip_torque);
    if (kept == deflection) continue;
    for (int a = 0; a < 3; ++a) m_->qpos_spring[adr[a]] = d_->qpos[adr[a]] - kept[a];
  }
}

void Cell::measure_wrench() noexcept {
  // The flange's wrench on the tool, at the sensor's site; the world's on the tool is its
  // opposite. Then about the tool point.
  const Wrench flange_on_tool = parent_wrench_at_site(m_, d_, site_);
  wrench_ = (-1.0 * flange_on_tool)
                .shifted(layout_.flange_T_tool.position - layout_.flange_T_sensor.position);
}

}  // namespace smp::sim
