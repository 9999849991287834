#include "smp/ursim/fault_plan.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdlib>

namespace smp::ursim {
namespace {

// Each kind: its name, whether it takes a value, its default and range, the value's unit.
struct KindInfo {
  InjectedFaultKind kind;
  std::string_view name;
  bool valued;
  double fallback, min, max;
  std::string_view unit;
};

constexpr std::array<KindInfo, 13> kKinds = {{
    {InjectedFaultKind::kEmergencyStop, "emergency_stop", false, 0, 0, 0, ""},
    {InjectedFaultKind::kProtectiveStop, "protective_stop", false, 0, 0, 0, ""},
    {InjectedFaultKind::kRtdeStop, "rtde_stop", false, 0, 0, 0, ""},
    {InjectedFaultKind::kRtdeClose, "rtde_close", false, 0, 0, 0, ""},
    {InjectedFaultKind::kRtdeDrop, "rtde_drop", true, 0.05, 0.002, 60, "s"},
    {InjectedFaultKind::kRtdeRepeat, "rtde_repeat", true, 0.05, 0.002, 60, "s"},
    {InjectedFaultKind::kRtdeDelay, "rtde_delay", true, 0.005, 0.002, 0.12, "s"},
    {InjectedFaultKind::kReverseClose, "reverse_close", false, 0, 0, 0, ""},
    {InjectedFaultKind::kReverseUnread, "reverse_unread", false, 0, 0, 0, ""},
    {InjectedFaultKind::kFtFreeze, "ft_freeze", false, 0, 0, 0, ""},
    {InjectedFaultKind::kFtBias, "ft_bias", true, 10, -1000, 1000, "N"},
    {InjectedFaultKind::kFtSaturate, "ft_saturate", true, 5, 0.1, 1000, "N"},
    {InjectedFaultKind::kJointLimit, "joint_limit", false, 0, 0, 0, ""},
}};

const KindInfo* info_of(std::string_view name) noexcept {
  for (const KindInfo& k : kKinds)
    if (k.name == name) return &k;
  return nullptr;
}

// A number as the whole of `text`, or NaN.
double number_of(const std::string& text) noexcept {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() ? v : std::nan("");
}

}  // namespace

std::string_view injected_fault_name(InjectedFaultKind kind) noexcept {
  for (const KindInfo& k : kKinds)
    if (k.kind == kind) return k.name;
  return "unknown";
}

const std::vector<InjectedFaultKind>& injected_fault_kinds() {
  static const std::vector<InjectedFaultKind> kinds = [] {
    std::vector<InjectedFaultKind> v;
    for (const KindInfo& k : kKinds) v.push_back(k.kind);
    return v;
  }();
  return kinds;
}

std::optional<InjectedFault> parse_injected_fault(std::string_view text, std::string* why) {
  const auto fail = [&](std::string reason) -> std::optional<InjectedFault> {
    if (why != nullptr) *why = std::move(reason);
    return std::nullopt;
  };
  const std::size_t at = text.find('@');
  if (at == std::string_view::npos)
    return fail(fmt::format("'{}': expected KIND@SECONDS[:VALUE], e.g. rtde_drop@1.5:0.03", text));
  const KindInfo* kind = info_of(text.substr(0, at));
  if (kind == nullptr) {
    std::string names;
    for (const KindInfo& k : kKinds) names += (names.empty() ? "" : ", ") + std::string(k.name);
    return fail(fmt::format("'{}': no fault '{}' (there are {})", text, text.substr(0, at), names));
  }
  const std::string_view rest = text.substr(at + 1);
  const std::size_t colon = rest.find(':');
  InjectedFault f;
  f.kind = kind->kind;
  f.at = number_of(std::string(rest.substr(0, colon)));
  if (!std::isfinite(f.at) || f.at < 0 || f.at > 86400)
    return fail(fmt::format("'{}': the time '{}' is not a number of seconds in [0, 86400]", text,
                            rest.substr(0, colon)));
  f.value = kind->fallback;
  if (colon != std::string_view::npos) {
    if (!kind->valued) return fail(fmt::format("'{}': {} takes no value", text, kind->name));
    f.value = number_of(std::string(rest.substr(colon + 1)));
    if (!std::isfinite(f.value) || f.value < kind->min || f.value > kind->max)
      return fail(fmt::format("'{}': {}'s value '{}' is not a number of {} in [{}, {}]", text,
                              kind->name, rest.substr(colon + 1), kind->unit, kind->min,
                              kind->max));
  }
  return f;
}

}  // namespace smp::ursim
