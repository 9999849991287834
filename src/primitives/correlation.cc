#include "smp/primitives/correlation.h"

#include <fmt/format.h>

#include <cmath>

namespace smp {
namespace {

constexpr std::size_t kMinWindow = 8;  // samples per period below which eq. (2) means little

std::size_t window_samples(std::string_view type, const Dither& d, const Signals& bus) {
  if (!(bus.dt > 0.0) || !std::isfinite(bus.dt)) {
    throw ParamError(std::string(type), "command",
                     fmt::format("needs a positive control period, got dt = {:g} s", bus.dt));
  }
  const double n = std::round(d.period() / bus.dt);
  if (n < static_cast<double>(kMinWindow)) {
    throw ParamError(
        std::string(type), "command",
        fmt::format("reads a dither whose period {:g} s is only {:g} samples at dt = "
                    "{:g} s; the window needs at least {} (lower the dither frequency)",
                    d.period(), n, bus.dt, kMinWindow));
  }
  return static_cast<std::size_t>(n);
}

const Vec6* other_signal(Correlation::Against a, const Signals& bus) {
  switch (a) {
    case Correlation::Against::kReferenceVelocity: return &bus.v_ref_prev.vector;
    case Correlation::Against::kCommandedVelocity: return &bus.v_cmd_prev.vector;
    case Correlation::Against::kMeasuredVelocity: return &bus.twist.vector;
    case Correlation::Against::kWrench: return &bus.wrench.vector;
  }
  return &bus.v_ref_prev.vector;
}

}  // namespace

TypeDescription<CorrelationParams> Correlation::description() {
  using P = Params;
  return {
      .type = "correlation",
      .summary = "normalised correlation of a dither's command with the motion it caused",
      .inputs = {{"command", SignalKind::kAction, "the dither's commanded velocity", "dither"},
                 {"signal", SignalKind::kAction, "reference velocity (or another bus signal)"}},
      .output = OutputKind::kSensing,
      .events = {Event::kGoal},
      .params = {real("threshold", &P::threshold, Quantity::kDimensionless, Range::closed(-2, 2),
                      "value of C that recognises the goal (pi^2/8 = 1.234 in free motion)"),
                 choice<&P::crossing>("crossing", "goal when C goes below or above the threshold"),
                 choice<&P::against>("against", "signal correlated with the dither's command"),
                 real("hold", &P::hold, Quantity::kTime, Range::closed(0, 10),
                      "time C must stay past the threshold")},
  };
}

Correlation::Correlation(const Params& p, const Dither& command, const Signals& bus)
    : PrimitiveBase(p),
      command_(&command),
      other_(other_signal(p.against, bus)),
      other_is_previous_(p.against == Against::kReferenceVelocity ||
                         p.against == Against::kCommandedVelocity),
      window_(window_samples(type_name(), command, bus)) {}

void Correlation::reset(const Signals&) noexcept {
  out_ = Output{};
  window_.reset();
  have_previous_ = false;
  past_ = false;
  raised_ = false;
}

void Correlation::step(const Signals& s) noexcept {
  out_.events.clear();
  const double command_now = command_->output().sensing[Dither::kVelocity];
  const double other = command_->axis_tool().dot(*other_);
  if (other_is_previous_) {
    if (have_previous_) window_.push(previous_command_, other);
    previous_command_ = command_now;
    have_previous_ = true;
  } else {
    window_.push(command_now, other);
  }

  const double c = window_.value();
  out_.sensing[kValue] = c;
  const bool past = window_.valid() &&
                    (p_.crossing == Crossing::kBelow ? c < p_.threshold : c > p_.threshold);
  if (past && !past_) past_since_ = s.t;
  past_ = past;
  if (past && !raised_ && s.t - past_since_ >= p_.hold - 1e-9) {
    out_.events.insert(Event::kGoal);
    raised_ = true;
  }
}

}  // namespace smp
