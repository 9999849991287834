#include "smp/primitives/timeout.h"

namespace smp {

TypeDescription<TimeoutParams> Timeout::description() {
  using P = Params;
  return {
      .type = "timeout",
      .summary = "raises timeout when a time has elapsed since activation",
      .output = OutputKind::kSensing,
      .events = {Event::kTimeout},
      .params = {real("duration", &P::duration, Quantity::kTime, Range::open_closed(0, 3600),
                      "time allowed since activation", true)},
  };
}

void Timeout::reset(const Signals& s) noexcept {
  rearm();
  t0_ = s.t;
}

void Timeout::step(const Signals& s) noexcept {
  const double elapsed = s.t - t0_;
  report(elapsed, elapsed >= p_.duration - 1e-3 * s.dt, Event::kTimeout);
}

}  // namespace smp
