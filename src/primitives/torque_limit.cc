#include "smp/primitives/torque_limit.h"

namespace smp {

TypeDescription<TorqueLimitParams> TorqueLimit::description() {
  using P = Params;
  return {
      .type = "torque_limit",
      .summary = "raises limit when the torque on the tool reaches a threshold",
      .inputs = {{"wrench", SignalKind::kSensor, "conditioned wrench on the tool, tool frame"}},
      .output = OutputKind::kSensing,
      .events = {Event::kLimit},
      .params = {real("limit", &P::limit, Quantity::kTorque, Range::open_closed(0, 100),
                      "torque limit", true),
                 direction_param<P>(),
                 choice<&P::frame>("frame", "frame the direction is given in")},
  };
}

TorqueLimit::TorqueLimit(const Params& p)
    : ThresholdBase(p), unit_(unit_or_zero(type_name(), p_.direction)) {}

void TorqueLimit::reset(const Signals&) noexcept { rearm(); }

void TorqueLimit::step(const Signals& s) noexcept {
  const Vec3 unit_tool = rotation_between(Frame::kTool, p_.frame, s.task_T_tool) * unit_;
  const double value = measure(s.wrench.torque(), unit_tool);
  report(value, value >= p_.limit, Event::kLimit);
}

}  // namespace smp
