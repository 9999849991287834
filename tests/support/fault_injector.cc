#include "support/fault_injector.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace smp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool wrench_channel(InjectionChannel c) noexcept { return c <= InjectionChannel::kTz; }

double& value(RobotState& s, InjectionChannel c) noexcept {
  const int i = static_cast<int>(c);
  if (i < 6) return s.wrench.wrench.vector[i];
  if (i < 9) return s.task_T_tool.position[i - 6];
  return s.twist.vector[i - 9];
}

}  // namespace

const char* injection_name(InjectionKind kind) noexcept {
  switch (kind) {
    case InjectionKind::kNaN: return "nan";
    case InjectionKind::kPosInf: return "+inf";
    case InjectionKind::kNegInf: return "-inf";
    case InjectionKind::kDropout: return "dropout";
    case InjectionKind::kFrozen: return "frozen";
    case InjectionKind::kSpike: return "spike";
    case InjectionKind::kStepBias: return "step_bias";
    case InjectionKind::kRampBias: return "ramp_bias";
    case InjectionKind::kCount: break;
  }
  return "unknown";
}

const char* injection_channel_name(InjectionChannel channel) noexcept {
  static constexpr const char* names[] = {"fx", "fy", "fz", "tx", "ty", "tz", "x", "y",
                                          "z",  "vx", "vy", "vz", "wx", "wy", "wz"};
  const auto i = static_cast<std::size_t>(channel);
  return i < std::size(names) ? names[i] : "unknown";
}

FaultInjector::FaultInjector(SimulatedRobot& inner, std::size_t command_log)
    : inner_(inner), log_capacity_(command_log) {
  log_.reserve(command_log);
}

void FaultInjector::add(const Injection& j) {
  if (count_ == kCapacity) throw std::length_error("FaultInjector: more than kCapacity injections");
  if (j.channel >= InjectionChannel::kCount || j.kind >= InjectionKind::kCount)
    throw std::invalid_argument("FaultInjector: no such kind or channel");
  const bool needs_wrench = j.kind == InjectionKind::kSpike || j.kind == InjectionKind::kStepBias ||
                            j.kind == InjectionKind::kRampBias;
  if (needs_wrench && !wrench_channel(j.channel))
    throw std::invalid_argument("FaultInjector: spikes and biases go on a wrench channel");
  Injection k = j;
  k.started_cycle = -1;
  k.started_t = kNaN;
  injections_[count_++] = k;
}

Injection FaultInjector::random(std::uint64_t seed, std::int64_t first, std::int64_t last,
                                double force_scale) {
  std::mt19937_64 rng(seed);
  auto uniform_int = [&](std::int64_t a, std::int64_t b) {
    return std::uniform_int_distribution<std::int64_t>(a, b)(rng);
  };
  Injection j;
  j.kind = static_cast<InjectionKind>(uniform_int(0, static_cast<int>(InjectionKind::kCount) - 1));
  const bool non_finite = j.kind <= InjectionKind::kNegInf;
  j.channel = static_cast<InjectionChannel>(
      uniform_int(0, (non_finite ? static_cast<int>(InjectionChannel::kCount) : 6) - 1));
  j.start = uniform_int(first, last);
  j.duration = non_finite ? uniform_int(1, 50) : -1;
  const double scale = wrench_channel(j.channel) && static_cast<int>(j.channel) >= 3
                           ? force_scale / 20.0  // N m: a force at 50 mm
                           : force_scale;
  const double sign = uniform_int(0, 1) ? 1.0 : -1.0;
  const double size = std::uniform_real_distribution<double>(0.1, 2.0)(rng);
  if (j.kind == InjectionKind::kSpike || j.kind == InjectionKind::kStepBias)
    j.magnitude = sign * size * scale;
  if (j.kind == InjectionKind::kRampBias) j.magnitude = sign * size * scale;  // per s
  return j;
}

bool FaultInjector::active(const Injection& j) const noexcept {
  return cycle_ >= j.start && (j.duration < 0 || cycle_ < j.start + j.duration);
}

void FaultInjector::apply(std::size_t i, RobotState& s) noexcept {
  Injection& j = injections_[i];
  const bool first = j.started_cycle < 0;
  WrenchSample& held = held_[i];
  switch (j.kind) {
    case InjectionKind::kNaN: value(s, j.channel) = kNaN; break;
    case InjectionKind::kPosInf: value(s, j.channel) = kInf; break;
    case InjectionKind::kNegInf: value(s, j.channel) = -kInf; break;
    case InjectionKind::kDropout:
      if (first) held = have_read_ ? previous_ : s.wrench;
      s.wrench = held;
      break;
    case InjectionKind::kFrozen:
      if (first) held.wrench = have_read_ ? previous_.wrench : s.wrench.wrench;
      s.wrench.wrench = held.wrench;
      break;
    case InjectionKind::kSpike:
      if (first) held.seq = s.wrench.seq;
      if (s.wrench.seq != held.seq) return;  // the spiked sample has passed
      value(s, j.channel) += j.magnitude;
      break;
    case InjectionKind::kStepBias: value(s, j.channel) += j.magnitude; break;
    case InjectionKind::kRampBias:
      if (first) held.stamp = s.t;
      value(s, j.channel) += j.magnitude * (s.t - held.stamp);
      break;
    case InjectionKind::kCount: return;
  }
  if (first) {
    j.started_cycle = cycle_;
    j.started_t = s.t;
  }
}

void FaultInjector::read(RobotState& state) noexcept {
  inner_.read(state);
  for (std::size_t i = 0; i < count_; ++i) {
    if (active(injections_[i])) apply(i, state);
  }
  previous_ = state.wrench;
  have_read_ = true;
}

void FaultInjector::write(const Twist& v) noexcept {
  ++commands_;
  if (!v.vector.allFinite()) {
    ++non_finite_;
    if (first_non_finite_ < 0) first_non_finite_ = cycle_;
  }
  if (log_.size() < log_capacity_) log_.push_back(v);
  last_ = v;
  inner_.write(v);
}

void FaultInjector::advance(double dt) noexcept {
  inner_.advance(dt);
  ++cycle_;
}

}  // namespace smp
