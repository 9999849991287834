#include "smp/ursim/fault_plan.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdlib>

namespace smp::ursim {
namespace {

constexpr std::array<std::pair<InjectedFaultKind, std::string_view>, 5> kNames = {{
    {InjectedFaultKind::kEmergencyStop, "emergency_stop"},
    {InjectedFaultKind::kProtectiveStop, "protective_stop"},
    {InjectedFaultKind::kRtdeStop, "rtde_stop"},
    {InjectedFaultKind::kRtdeClose, "rtde_close"},
    {InjectedFaultKind::kReverseClose, "reverse_close"},
}};

}  // namespace

std::string_view injected_fault_name(InjectedFaultKind kind) noexcept {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "unknown";
}

std::optional<InjectedFault> parse_injected_fault(std::string_view text, std::string* why) {
  const auto fail = [&](std::string reason) -> std::optional<InjectedFault> {
    if (why != nullptr) *why = std::move(reason);
    return std::nullopt;
  };
  const std::size_t at = text.find('@');
  if (at == std::string_view::npos)
    return fail(fmt::format("'{}': expected KIND@SECONDS, e.g. rtde_stop@1.5", text));
  const std::string_view kind = text.substr(0, at);
  InjectedFault f;
  bool known = false;
  std::string names;
  for (const auto& [k, name] : kNames) {
    if (name == kind) f.kind = k, known = true;
    names += names.empty() ? std::string(name) : ", " + std::string(name);
  }
  if (!known) return fail(fmt::format("'{}': no fault '{}' (there are {})", text, kind, names));
  const std::string seconds(text.substr(at + 1));
  char* end = nullptr;
  f.at = std::strtod(seconds.c_str(), &end);
  if (seconds.empty() || end != seconds.c_str() + seconds.size() || !std::isfinite(f.at) ||
      f.at < 0 || f.at > 86400)
    return fail(fmt::format("'{}': the time '{}' is not a number of seconds in [0, 86400]", text,
                            seconds));
  return f;
}

}  // namespace smp::ursim
