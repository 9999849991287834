#include "smp/primitives/contact_monitor.h"

#include <fmt/format.h>

#include <cmath>

#include "smp/spatial/rotation_vector.h"

namespace smp {

namespace {

constexpr std::size_t kPhase = slot(kContactSensing, "phase");
constexpr std::size_t kForce = slot(kContactSensing, "force");    // N, opposing
constexpr std::size_t kTravel = slot(kContactSensing, "travel");  // m, along the direction

}  // namespace

void check_contact_params(std::string_view type, const ContactParams& p) {
  if (!(p.max_force > p.force_threshold)) {
    throw ParamError(std::string(type), "max_force",
                     fmt::format("= {:g} N must exceed force_threshold = {:g} N", p.max_force,
                                 p.force_threshold));
  }
  if (p.align_arm > 0 && !(p.align_axis.norm() > 1e-9)) {
    throw ParamError(std::string(type), "align_axis",
                     "must not be zero when align_arm is set (the turn is measured about it)");
  }
}

void ContactMonitor::reset(const Vec3& start_task) noexcept {
  phase_ = ContactPhase::kSeeking;
  start_ = start_task;
  contact_position_ = start_task;
  rest_ = start_task;
  above_ = false;
  above_since_ = 0.0;
  travel_ = 0.0;
}

void ContactMonitor::sense(double opposing,
                           std::array<double, kMaxSensingOutputs>& sensing) const noexcept {
  sensing[kPhase] = static_cast<double>(phase_);
  sensing[kForce] = opposing;
  sensing[kTravel] = travel_;
}

void ContactMonitor::update(double t, double opposing, const Pose& task_T_tool, const Vec3& d_task,
                            const Vec3& v_ref_task, double dt, EventSet& events) noexcept {
  const Vec3& position = task_T_tool.position;
  rest_ += v_ref_task * dt;
  if (phase_ == ContactPhase::kFault) return;
  if (opposing > p_.max_force) {
    phase_ = ContactPhase::kFault;
    events.insert(Event::kOverForce);
    return;
  }
  switch (phase_) {
    case ContactPhase::kSeeking: {
      travel_ = (position - start_).dot(d_task);
      if (opposing >= p_.force_threshold) {
        if (!above_) above_since_ = t;
        above_ = true;
        // A tolerance of 1 ns absorbs the rounding of t accumulated in steps of dt.
        if (t - above_since_ >= p_.debounce - 1e-9) {
          phase_ = ContactPhase::kMaintaining;
          contact_position_ = position;
          contact_orientation_ = task_T_tool.orientation;
          travel_ = 0.0;
          events.insert(Event::kContact);
          return;
        }
      } else {
        above_ = false;
      }
      if (travel_ > p_.max_distance) {
        phase_ = ContactPhase::kFault;
        events.insert(Event::kNoContact);
      }
      return;
    }
    case ContactPhase::kMaintaining:
      travel_ = ((p_.lost_at_rest ? rest_ : position) - contact_position_).dot(d_task);
      if (p_.align_arm > 0) {  // the turn since contact, task frame, about align_axis
        const Vec3 turn =
            rotation_vector_from_quat(task_T_tool.orientation * contact_orientation_.conjugate());
        travel_ -= p_.align_arm * std::abs(std::sin(turn.dot(align_unit_)));
      }
      if (travel_ > p_.lost_distance) {
        phase_ = ContactPhase::kLost;
        events.insert(Event::kContactLost);
      }
      return;
    case ContactPhase::kLost:
    case ContactPhase::kFault: return;
  }
}

}  // namespace smp
