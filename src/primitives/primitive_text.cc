#include "smp/primitives/primitive_text.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "smp/config/fields.h"
#include "smp/config/quantity.h"

namespace smp {
namespace {

bool unbounded(const Range& r) { return std::isinf(r.min) && r.min < 0 && std::isinf(r.max); }

}  // namespace

std::string param_default_text(const ParamInfo& p) {
  return p.required ? "required" : config::value_text(p, p.default_value);
}

std::string param_range_text(const ParamInfo& p) {
  switch (p.type) {
    case ParamType::kChoice: {
      std::string s;
      for (auto c : p.choices) s += (s.empty() ? "one of " : ", ") + std::string(c);
      return s;
    }
    case ParamType::kBoolean: return "true or false";
    case ParamType::kMatrix6: return "PSD symmetric part";
    case ParamType::kVector3:
      return unbounded(p.range) ? "finite" : "norm " + p.range.text(p.quantity);
    case ParamType::kWrench6:
      return unbounded(p.range) ? "finite"
                                : "each component " + p.range.text(Quantity::kDimensionless);
    case ParamType::kArray5: {
      std::string s;
      for (const ArrayElement& e : p.elements) {
        s += fmt::format("{}{} {}", s.empty() ? "" : ", ", e.name, e.range.text(e.quantity));
      }
      return s;
    }
    case ParamType::kUint64: return "0 to 2^64 - 1";
    case ParamType::kText: return "any";
    default: return unbounded(p.range) ? "finite" : p.range.text(p.quantity);
  }
}

// "N, N m" for a wrench.
std::string param_unit_text(const ParamInfo& p) {
  if (p.type == ParamType::kWrench6) {
    return fmt::format("{}; {}", si_unit(p.quantity), si_unit(p.torque_quantity));
  }
  if (p.type == ParamType::kArray5) {
    std::string s;
    for (const ArrayElement& e : p.elements) {
      const auto u = si_unit(e.quantity);
      s += fmt::format("{}{}", s.empty() ? "" : ", ", u.empty() ? "1" : u);
    }
    return s;
  }
  const auto u = si_unit(p.quantity);
  return u.empty() ? "" : std::string(u);
}

std::string events_text(const EventSet& events) {
  std::string s;
  for (const std::string& name : event_names(events)) {
    s += (s.empty() ? "" : ", ") + name;
    if (is_fault(*event_from_name(name))) s += " (fault)";
  }
  return s.empty() ? "none" : s;
}

std::string output_text(const PrimitiveInfo& info) {
  if (info.output == OutputKind::kSensing) return "sensing";
  return info.sink == ActionSink::kReference ? "action, summed into v_ref"
                                             : "action, summed into v_cmd";
}

std::string primitive_text(const PrimitiveInfo& info) {
  std::string out;
  auto to = std::back_inserter(out);
  fmt::format_to(to, "{} ({}): {}\n", info.type, class_name(info.primitive_class()), info.summary);
  fmt::format_to(to, "  output: {}\n", output_text(info));
  for (const PortInfo& in : info.inputs) {
    fmt::format_to(to, "  input {}: {} ({})\n", in.name,
                   in.kind == SignalKind::kSensor ? "sensor" : "action", in.doc);
  }
  for (const ParamInfo& p : info.params) {
    fmt::format_to(to, "  {:<18} {:<10} {:<28} default {:<16} {}\n", p.name,
                   param_type_name(p.type), param_range_text(p), param_default_text(p), p.doc);
  }
  for (const SensingInfo& s : info.sensing_outputs) {
    const auto unit = si_unit(s.quantity);
    fmt::format_to(to, "  sensing {}.{}{}\n", info.type, s.name,
                   unit.empty() ? "" : fmt::format(" [{}]", unit));
  }
  fmt::format_to(to, "  events: {}\n\n", events_text(info.events));
  return out;
}

std::string primitive_markdown(const PrimitiveInfo& info) {
  std::string out;
  auto to = std::back_inserter(out);
  fmt::format_to(to, "## `{}`\n\n{}. Class: {} (Table 1); output: {}.\n\n", info.type, info.summary,
                 class_name(info.primitive_class()), output_text(info));
  if (!info.inputs.empty()) {
    fmt::format_to(to, "Inputs:");
    for (const PortInfo& in : info.inputs) {
      fmt::format_to(to, " `{}` ({}, {});", in.name,
                     in.kind == SignalKind::kSensor ? "sensor" : "action", in.doc);
    }
    fmt::format_to(to, "\n\n");
  }
  fmt::format_to(to, "| parameter | type | valid | default | meaning |\n|---|---|---|---|---|\n");
  for (const ParamInfo& p : info.params) {
    fmt::format_to(to, "| `{}` | {} | {} | {} | {} |\n", p.name, param_type_name(p.type),
                   param_range_text(p), param_default_text(p), p.doc);
  }
  fmt::format_to(to, "\n");
  if (!info.sensing_outputs.empty()) {
    fmt::format_to(to, "Sensing outputs:");
    for (const SensingInfo& s : info.sensing_outputs) {
      const auto unit = si_unit(s.quantity);
      fmt::format_to(to, " `{}`{};", s.name, unit.empty() ? "" : fmt::format(" ({})", unit));
    }
    fmt::format_to(to, "\n\n");
  }
  fmt::format_to(to, "Events: {}.\n\n", events_text(info.events));
  return out;
}

}  // namespace smp
