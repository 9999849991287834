#include "smp/primitives/force_limit.h"

namespace smp {

TypeDescription<ForceLimitParams> ForceLimit::description() {
  using P = Params;
  return {
      .type = "force_limit",
      .summary = "raises limit when the force on the tool reaches a threshold",
      .inputs = {{"wrench", SignalKind::kSensor, "conditioned wrench on the tool, tool frame"}},
      .output = OutputKind::kSensing,
      .events = {Event::kLimit},
      .params = {real("limit", &P::limit, Quantity::kForce, Range::open_closed(0, 1000),
                      "force limit", true),
                 direction_param<P>(),
                 choice<&P::frame>("frame", "frame the direction is given in")},
  };
}

ForceLimit::ForceLimit(const Params& p)
    : ThresholdBase(p), unit_(unit_or_zero(type_name(), p_.direction)) {}

void ForceLimit::reset(const Signals&) noexcept { rearm(); }

void ForceLimit::step(const Signals& s) noexcept {
  const Vec3 unit_tool = rotation_between(Frame::kTool, p_.frame, s.task_T_tool) * unit_;
  const double value = measure(s.wrench.force(), unit_tool);
  report(value, value >= p_.limit, Event::kLimit);
}

}  // namespace smp
