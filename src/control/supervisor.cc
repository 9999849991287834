#include "smp/control/supervisor.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace smp {
namespace {

void positive(const char* field, double v, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    std::ostringstream os;
    os << "supervisor." << field << " must be > 0 " << unit << ", is " << v;
    throw std::invalid_argument(os.str());
  }
}

// Scales v (a 3-vector block) to norm at most `max`; true if it had to.
template <class V>
bool clamp_norm(V&& v, double max) noexcept {
  const double n = v.norm();
  if (n <= max) return false;
  v *= max / n;
  return true;
}

constexpr const char* kChannelNames[] = {
    "none",      "raw.fx",    "raw.fy",    "raw.fz",    "raw.tx",     "raw.ty",
    "raw.tz",    "stamp",     "pose.x",    "pose.y",    "pose.z",     "pose.qw",
    "pose.qx",   "pose.qy",   "pose.qz",   "twist.vx",  "twist.vy",   "twist.vz",
    "twist.wx",  "twist.wy",  "twist.wz",  "wrench.fx", "wrench.fy",  "wrench.fz",
    "wrench.tx", "wrench.ty", "wrench.tz", "v_ref.vx",  "v_ref.vy",   "v_ref.vz",
    "v_ref.wx",  "v_ref.wy",  "v_ref.wz",  "seq",       "wrench.|f|", "wrench.|t|"};
static_assert(std::size(kChannelNames) == static_cast<std::size_t>(FaultChannel::kCount));

FaultChannel offset(FaultChannel first, int i) noexcept {
  return static_cast<FaultChannel>(static_cast<int>(first) + i);
}

}  // namespace

void validate(const SupervisorLimits& l) {
  positive("max_linear_velocity", l.max_linear_velocity, "m/s");
  positive("max_angular_velocity", l.max_angular_velocity, "rad/s");
  positive("max_linear_acceleration", l.max_linear_acceleration, "m/s^2");
  positive("max_angular_acceleration", l.max_angular_acceleration, "rad/s^2");
  positive("max_force", l.max_force, "N");
  positive("max_torque", l.max_torque, "N m");
  positive("stale_time", l.stale_time, "s");
  positive("stale_fault_time", l.stale_fault_time, "s");
  if (l.stale_time + l.stale_fault_time > 0.5) {
    std::ostringstream os;
    os << "supervisor.stale_fault_time must be <= 0.5 s - supervisor.stale_time, is "
       << l.stale_fault_time;
    throw std::invalid_argument(os.str());
  }
  if (!(l.retreat_speed >= 0.0) || l.retreat_speed > l.max_linear_velocity) {
    throw std::invalid_argument("supervisor.retreat_speed must be >= 0 m/s and at most max_linear_velocity, is " +
                                std::to_string(l.retreat_speed));
  }
  if (!(l.retreat_time >= 0.0) || l.retreat_time > 0.5) {
    throw std::invalid_argument("supervisor.retreat_time must be >= 0 s and <= 0.5 s, is " +
                                std::to_string(l.retreat_time));
  }
  if (l.frozen_samples < 0) {
    throw std::invalid_argument("supervisor.frozen_samples must be >= 0, is " +
                                std::to_string(l.frozen_samples));
  }
}

const char* fault_name(FaultKind kind) noexcept {
  switch (kind) {
    case FaultKind::kNone: return "none";
    case FaultKind::kNonFiniteSensing: return "non_finite_sensing";
    case FaultKind::kNonFiniteCommand: return "non_finite_command";
    case FaultKind::kStaleSensor: return "stale_sensor";
    case FaultKind::kFrozenSensor: return "frozen_sensor";
    case FaultKind::kForceLimit: return "force_limit";
    case FaultKind::kTorqueLimit: return "torque_limit";
  }
  return "unknown";
}

const char* channel_name(FaultChannel channel) noexcept {
  const auto i = static_cast<std::size_t>(channel);
  return i < std::size(kChannelNames) ? kChannelNames[i] : "unknown";
}

Supervisor::Supervisor(const SupervisorLimits& limits, double dt) : limits_(limits), dt_(dt) {
  validate(limits);
  if (!(dt > 0.0)) throw std::invalid_argument("the supervisor's control period must be > 0 s");
  // A hold after more than stale_time without a new sample; the fault after more than
  // stale_time + stale_fault_time (counted in cycles, the cycle's own clock).
  stale_cycles_ = static_cast<std::int64_t>(std::floor(limits.stale_time / dt + 1e-9));
  stale_fault_cycles_ = static_cast<std::int64_t>(
      std::floor((limits.stale_time + limits.stale_fault_time) / dt + 1e-9));
}

void Supervisor::reset() noexcept {
  fault_ = FaultRecord();
  have_sample_ = false;
  identical_ = 0;
  holding_ = false;
  v_ref_ = Twist::Zero();
  out_ = Twist::Zero();
  retreat_ = Twist::Zero();
  retreat_cycles_ = 0;
}

void Supervisor::trip(FaultKind kind, FaultChannel channel, double value, double limit) noexcept {
  if (faulted()) return;
  fault_.kind = kind;
  fault_.channel = channel;
  fault_.t = static_cast<double>(cycle_) * dt_;
  fault_.cycle = cycle_;
  fault_.value = value;
  fault_.limit = limit;
  fault_.state = state_;
  fault_.conditioned = conditioned_;
  fault_.v_ref = v_ref_;
}

bool Supervisor::finite_sensing(const RobotState& s, const Wrench& conditioned) noexcept {
  for (int i = 0; i < 6; ++i) {
    const double v = s.wrench.wrench.vector[i];
    if (!std::isfinite(v))
      return trip(FaultKind::kNonFiniteSensing, offset(FaultChannel::kRawFx, i), v, 0.0), false;
  }
  if (!std::isfinite(s.wrench.stamp))
    return trip(FaultKind::kNonFiniteSensing, FaultChannel::kStamp, s.wrench.stamp, 0.0), false;
  for (int i = 0; i < 3; ++i) {
    const double v = s.task_T_tool.position[i];
    if (!std::isfinite(v))
      return trip(FaultKind::kNonFiniteSensing, offset(FaultChannel::kPoseX, i), v, 0.0), false;
  }
  const Quat& q = s.task_T_tool.orientation;
  const double qv[4] = {q.w(), q.x(), q.y(), q.z()};
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(qv[i]))
      return trip(FaultKind::kNonFiniteSensing, offset(FaultChannel::kPoseQw, i), qv[i], 0.0),
             false;
  }
  for (int i = 0; i < 6; ++i) {
    const double v = s.twist.vector[i];
    if (!std::isfinite(v))
      return trip(FaultKind::kNonFiniteSensing, offset(FaultChannel::kTwistVx, i), v, 0.0), false;
  }
  for (int i = 0; i < 6; ++i) {
    const double v = conditioned.vector[i];
    if (!std::isfinite(v))
      return trip(FaultKind::kNonFiniteSensing, offset(FaultChannel::kWrenchFx, i), v, 0.0), false;
  }
  return true;
}

bool Supervisor::fresh(const WrenchSample& sample) noexcept {
  const bool is_new = !have_sample_ || (sample.seq != last_seq_ && sample.stamp > last_stamp_);
  if (is_new) {
    const bool same = have_sample_ && sample.wrench.vector == last_wrench_;
    identical_ = same ? identical_ + 1 : 0;
    have_sample_ = true;
    last_seq_ = sample.seq;
    last_stamp_ = sample.stamp;
    last_wrench_ = sample.wrench.vector;
    last_new_cycle_ = cycle_;
    holding_ = false;
    if (limits_.frozen_samples > 0 && identical_ >= limits_.frozen_samples) {
      trip(FaultKind::kFrozenSensor, FaultChannel::kNone, identical_, limits_.frozen_samples);
      return false;
    }
    return true;
  }
  const std::int64_t without = cycle_ - last_new_cycle_;  // cycles since the last new sample
  if (without > stale_fault_cycles_) {
    trip(FaultKind::kStaleSensor, FaultChannel::kSeq, static_cast<double>(without) * dt_,
         limits_.stale_time + limits_.stale_fault_time);
    return false;
  }
  holding_ = without > stale_cycles_;
  return true;
}

bool Supervisor::sense(const RobotState& state, const Wrench& conditioned,
                       std::int64_t cycle) noexcept {
  if (faulted()) return false;
  cycle_ = cycle;
  state_ = state;
  conditioned_ = conditioned;
  if (!finite_sensing(state, conditioned)) return false;
  if (!fresh(state.wrench)) return false;
  const double f = conditioned.force().norm();
  const double t = conditioned.torque().norm();
  if (f > limits_.max_force || t > limits_.max_torque) {
    if (f > 0.0) {  // back off along the force: the contact that pushes on the tool unloads
      retreat_ = Twist(Vec3(conditioned.force() * (limits_.retreat_speed / f)), Vec3::Zero());
      retreat_cycles_ = static_cast<std::int64_t>(std::lround(limits_.retreat_time / dt_));
    }
    if (f > limits_.max_force)
      return trip(FaultKind::kForceLimit, FaultChannel::kForceNorm, f, limits_.max_force), false;
    return trip(FaultKind::kTorqueLimit, FaultChannel::kTorqueNorm, t, limits_.max_torque), false;
  }
  return true;
}

const Twist& Supervisor::command(const Twist& v_ref) noexcept {
  if (!faulted()) {
    for (int i = 0; i < 6; ++i) {
      if (!std::isfinite(v_ref.vector[i])) {
        trip(FaultKind::kNonFiniteCommand, offset(FaultChannel::kVrefVx, i), v_ref.vector[i], 0.0);
        break;
      }
    }
  }
  if (!faulted()) v_ref_ = v_ref;
  if (faulted() && retreat_cycles_ > 0) {  // a force or torque stop: back off, then hold
    --retreat_cycles_;
    out_ = retreat_;
    return out_;
  }
  if (faulted() || holding_) {
    out_ = Twist::Zero();
    return out_;
  }
  Twist target = v_ref;
  bool clamped = clamp_norm(target.linear(), limits_.max_linear_velocity);
  clamped = clamp_norm(target.angular(), limits_.max_angular_velocity) || clamped;
  if (clamped) ++clamped_;
  Twist step(Vec3(target.linear() - out_.linear()), Vec3(target.angular() - out_.angular()));
  clamp_norm(step.linear(), limits_.max_linear_acceleration * dt_);
  clamp_norm(step.angular(), limits_.max_angular_acceleration * dt_);
  out_.vector += step.vector;
  return out_;
}

}  // namespace smp
