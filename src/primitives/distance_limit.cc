#include "smp/primitives/distance_limit.h"

namespace smp {

TypeDescription<DistanceLimitParams> DistanceLimit::description() {
  using P = Params;
  return {
      .type = "distance_limit",
      .summary = "raises limit when the tool has moved a distance from where it was activated",
      .inputs = {{"pose", SignalKind::kSensor, "tool pose in the task frame"}},
      .output = OutputKind::kSensing,
      .events = {Event::kLimit},
      .params = {real("limit", &P::limit, Quantity::kLength, Range::open_closed(0, 2),
                      "distance from the position at activation", true),
                 direction_param<P>(),
                 choice<&P::frame>("frame",
                                   "frame the direction is given in (tool: as at activation)")},
  };
}

DistanceLimit::DistanceLimit(const Params& p)
    : ThresholdBase(p), unit_(unit_or_zero(type_name(), p_.direction)) {}

void DistanceLimit::reset(const Signals& s) noexcept {
  rearm();
  start_ = s.task_T_tool.position;
  unit_task_ = rotation_between(Frame::kTask, p_.frame, s.task_T_tool) * unit_;
}

void DistanceLimit::step(const Signals& s) noexcept {
  const double value = measure(s.task_T_tool.position - start_, unit_task_);
  report(value, value >= p_.limit, Event::kLimit);
}

}  // namespace smp
