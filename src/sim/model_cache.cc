#include "smp/sim/model_cache.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "smp/sim/arm_model.h"
#include "smp/sim/data_pool.h"

namespace smp::sim {
namespace {

// MuJoCo's compiler normalizes a body's quaternion by dividing by its norm (user_util.cc,
// mjuu_normvec), not as mju_normalize4 does: done the same way, the doubles are the same.
void normalize_as_compiler(double q[4]) {
  double n = 0.0;
  for (int i = 0; i < 4; ++i) n += q[i] * q[i];
  if (n < 1e-14) return;  // (mjEPS; a unit quaternion never is)
  n = std::sqrt(n);
  for (int i = 0; i < 4; ++i) q[i] /= n;
}

// Writes the start pose task_T_flange into a copy of a model compiled with another: what the
// compiler takes from the servo target's and the flange's `pos` and `quat` (their bodies' pose,
// the free joint's qpos0 and spring rest), the weld's relative pose left for mj_setConst to
// compute again from the new qpos0, as the compiler does for a weld without `relpose`. Then
// mj_setConst: every constant that depends on qpos0 (inverse weights, statistics, the weld).
void set_start_pose(mjModel* m, const Pose& f) {
  const int target = mj_name2id(m, mjOBJ_BODY, mjcf_names::kTarget);
  const int flange = mj_name2id(m, mjOBJ_BODY, mjcf_names::kFlange);
  const int joint = mj_name2id(m, mjOBJ_JOINT, mjcf_names::kFlange);
  if (target < 0 || flange < 0 || joint < 0 || m->neq != 1 || m->eq_type[0] != mjEQ_WELD)
    throw std::logic_error("the cell's model has no servo target welded to a free flange");
  const double pos[3] = {f.position.x(), f.position.y(), f.position.z()};
  double quat[4] = {f.orientation.w(), f.orientation.x(), f.orientation.y(), f.orientation.z()};
  normalize_as_compiler(quat);
  for (const int body : {target, flange}) {
    std::copy(pos, pos + 3, m->body_pos + 3 * body);
    std::copy(quat, quat + 4, m->body_quat + 4 * body);
  }
  // The target has no inertial: the compiler gives it its body frame as its inertial frame
  // (user_objects.cc, "ipos undefined: copy body frame into inertial").
  std::copy(pos, pos + 3, m->body_ipos + 3 * target);
  std::copy(quat, quat + 4, m->body_iquat + 4 * target);
  const int q = m->jnt_qposadr[joint];
  for (double* qpos : {m->qpos0 + q, m->qpos_spring + q}) {
    std::copy(pos, pos + 3, qpos);
    std::copy(quat, quat + 4, qpos + 3);
  }
  // The weld's data as the reader leaves it without relpose: anchor 0, relative pose 0 (to be
  // computed), torque scale kept.
  std::fill(m->eq_data, m->eq_data + 10, 0.0);
  MjDataPtr d = pooled_data(m);  // (this thread's, given back for the trial's cell)
  mj_setConst(m, d.get());
  give_back(std::move(d), m);
}

MjModelPtr copy_of(const mjModel* m) {
  mjModel* copy = mj_copyModel(nullptr, m);
  if (copy == nullptr) throw std::runtime_error("MuJoCo: cannot copy the cell's model");
  return MjModelPtr(copy);
}

bool has_servo_target(const WorldConfig& c) { return !has_arm(c.robot); }

}  // namespace

std::string model_key(const WorldConfig& config, const CellLayout& layout) {
  if (!has_servo_target(config)) return make_mjcf(config, layout);  // (no start pose in it)
  CellLayout canonical = layout;
  canonical.task_T_flange_start = Pose();  // (identity)
  return make_mjcf(config, canonical);
}

ModelCache::ModelCache(std::size_t capacity) : capacity_(std::max<std::size_t>(1, capacity)) {}

MjModelPtr ModelCache::model(const WorldConfig& config, const CellLayout& layout) {
  std::string key = model_key(config, layout);
  MjModelPtr hit;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = std::find_if(entries_.begin(), entries_.end(),
                                 [&](const Entry& e) { return e.key == key; });
    if (it != entries_.end()) {
      entries_.splice(entries_.begin(), entries_, it);  // most recently used
      ++counts_.hits;
      hit = copy_of(it->model.get());
    } else {
      ++counts_.misses;
    }
  }
  if (hit) {
    if (has_servo_target(config)) set_start_pose(hit.get(), layout.task_T_flange_start);
    return hit;
  }
  // Compiled outside the lock (compile_mjcf takes MuJoCo's own), from the whole text.
  MjModelPtr m = compile_mjcf(make_mjcf(config, layout));
  MjModelPtr kept = copy_of(m.get());
  const std::lock_guard<std::mutex> lock(mutex_);
  if (std::none_of(entries_.begin(), entries_.end(),
                   [&](const Entry& e) { return e.key == key; })) {
    entries_.push_front(Entry{std::move(key), std::move(kept)});
    if (entries_.size() > capacity_) entries_.pop_back();
  }
  return m;
}

ModelCache::Counts ModelCache::counts() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

}  // namespace smp::sim
