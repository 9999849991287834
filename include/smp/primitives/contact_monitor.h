#pragma once
// The paper's multi-state guarded move, as a reusable piece (used by GuardedMove and Sweep):
//   seeking --(opposing force >= threshold for `debounce` s)--> maintaining   raises contact
//   maintaining --(moved > lost_distance along the direction since contact)--> lost   contact_lost
//   any --(opposing force > max_force)--> fault   over_force
//   seeking --(travelled > max_distance along the direction)--> fault   no_contact
// The opposing force is -(F . d): the part pushing against what it moves into reads positive.
// With lost_at_rest, "moved" is to where the tool will come to rest rather than where it is: its
// position at activation plus the integral of the reference velocity since (what a servo that
// follows its commands reaches once they stop; a slower servo lags further behind its commands,
// and would carry the tool past lost_distance by its lag).
// With align_arm, a part whose face meets the surface by its end (turned by t about align_axis)
// and is then laid flat on it by a rotational accommodation has moved align_arm |sin t| along the
// direction while it turned; lost_distance counts from where the face lies flat, contact plus
// that, t the tool's turn about align_axis since contact.
#include <array>
#include <string_view>
#include <utility>
#include <vector>

#include "smp/primitives/primitive_base.h"

namespace smp {

enum class ContactPhase { kSeeking, kMaintaining, kLost, kFault };

// The parameters every contact-seeking primitive shares; a Params struct inherits them.
struct ContactParams {
  double force_threshold = 2.0;  // N, opposing force that counts as contact
  double debounce = 0.02;        // s, the force must stay over the threshold this long
  double stick_speed = 0.002;    // m/s, along the direction once in contact (keeps contact)
  double lost_distance = 0.01;   // m, travel along the direction after contact = contact lost
  double max_force = 50.0;       // N, opposing force above this is a fault
  double max_distance = 0.05;    // m, travel along the direction without contact is a fault
  bool lost_at_rest = false;     // lost_distance counts to where the tool will come to rest
  double align_arm = 0.0;        // m, from the tool's axis to the end of the face that meets first
  Vec3 align_axis = Vec3::UnitZ();  // 1, task frame: the turn that lays that face flat
};

// The sensing outputs every contact-seeking type has, in slot order.
inline constexpr auto kContactSensing =
    std::to_array<SensingInfo>({{"phase", Quantity::kDimensionless},
                                {"force", Quantity::kForce},
                                {"travel", Quantity::kLength}});

// A contact-seeking type's own parameter table followed by the shared parameters' entries.
template <class P>
std::vector<ParamSpec<P>> with_contact_params(std::vector<ParamSpec<P>> own) {
  own.insert(
      own.end(),
      {real<P>("force_threshold", &P::force_threshold, Quantity::kForce, Range::open_closed(0, 500),
               "opposing force that counts as contact"),
       real<P>("debounce", &P::debounce, Quantity::kTime, Range::closed(0, 1),
               "time the force must stay over the threshold"),
       real<P>("stick_speed", &P::stick_speed, Quantity::kVelocity, Range::closed(0, 0.5),
               "speed along the direction that keeps contact"),
       real<P>("lost_distance", &P::lost_distance, Quantity::kLength, Range::open_closed(0, 0.5),
               "travel along the direction after contact that means contact lost"),
       real<P>("max_force", &P::max_force, Quantity::kForce, Range::open_closed(0, 2000),
               "opposing force that is a fault"),
       real<P>("max_distance", &P::max_distance, Quantity::kLength, Range::open_closed(0, 2),
               "travel along the direction without contact that is a fault"),
       boolean<P>("lost_at_rest", &P::lost_at_rest,
                  "lost_distance counts to where the tool will come to rest (its start plus the "
                  "reference velocity's integral), not to where it is: the servo's lag does not "
                  "carry it further"),
       real<P>("align_arm", &P::align_arm, Quantity::kLength, Range::closed(0, 0.5),
               "from the tool's axis to the end of the part's face that meets the surface first: "
               "lost_distance counts from where that face lies flat (contact plus align_arm "
               "abs(sin t), t the tool's turn about align_axis since contact)"),
       vector3<P>("align_axis", &P::align_axis, Quantity::kDimensionless, Range::any(),
                  "task frame: the turn that lays the face flat is about it (any length but "
                  "zero)")});
  return own;
}

// The description every contact-seeking type shares (ports, events), with its own parameters
// ahead of the shared ones.
template <class P>
TypeDescription<P> contact_description(std::string_view type, std::string_view summary,
                                       std::vector<ParamSpec<P>> own) {
  return {
      .type = type,
      .summary = summary,
      .inputs = {{"wrench", SignalKind::kSensor, "conditioned wrench, tool frame"},
                 {"pose", SignalKind::kSensor, "tool position, task frame"}},
      .output = OutputKind::kAction,
      .sink = ActionSink::kCommand,
      .events = {Event::kContact, Event::kContactLost, Event::kOverForce, Event::kNoContact},
      .params = with_contact_params<P>(std::move(own)),
  };
}

// @throw ParamError when max_force <= force_threshold, or align_arm > 0 with a zero align_axis.
void check_contact_params(std::string_view type, const ContactParams& p);

class ContactMonitor {
 public:
  explicit ContactMonitor(const ContactParams& p)
      : p_(p),
        align_unit_(p.align_axis.squaredNorm() > 0 ? p.align_axis.normalized() : p.align_axis) {}

  // start_task: tool position at activation (m, task frame).
  void reset(const Vec3& start_task) noexcept;
  // opposing: -(F . d) in N; task_T_tool: the tool's pose (task frame); d_task: unit direction
  // in the task frame; v_ref_task: the reference velocity the robot was given over the last
  // period dt (m/s, task frame; Signals::v_ref_prev), for lost_at_rest. Inserts the events
  // raised into `events`.
  void update(double t, double opposing, const Pose& task_T_tool, const Vec3& d_task,
              const Vec3& v_ref_task, double dt, EventSet& events) noexcept;

  ContactPhase phase() const noexcept { return phase_; }
  // m, travel along the direction since activation (seeking) or since contact (maintaining).
  double travel() const noexcept { return travel_; }
  const Vec3& contact_position() const noexcept { return contact_position_; }  // m, task frame
  // This step's kContactSensing outputs; opposing: -(F . d) in N, as given to update().
  void sense(double opposing, std::array<double, kMaxSensingOutputs>& sensing) const noexcept;

 private:
  ContactParams p_;
  ContactPhase phase_ = ContactPhase::kSeeking;
  Vec3 start_ = Vec3::Zero();                    // m, task frame, activation position
  Vec3 contact_position_ = Vec3::Zero();         // m, task frame, where contact was declared
  Quat contact_orientation_ = Quat::Identity();  // the tool's, task frame, then
  Vec3 align_unit_ = Vec3::UnitZ();              // 1, task frame: align_axis normalised
  Vec3 rest_ = Vec3::Zero();  // m, task frame: where the tool will come to rest (start + integral)
  double above_since_ = 0.0;  // s, first sample of the current run over threshold
  bool above_ = false;
  double travel_ = 0.0;
};

}  // namespace smp
