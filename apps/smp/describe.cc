#include "describe.h"

#include <fmt/format.h>

#include <cmath>
#include <variant>

#include "smp/config/fields.h"
#include "smp/primitives/catalog.h"
#include "smp/sim/world_config.h"
#include "smp/sim/world_file.h"
#include "smp/diagnostics/diagnostics.h"
#include "smp/montecarlo/sweep_file.h"
#include "smp/montecarlo/tune_file.h"

namespace smp::cli {
namespace {

std::string default_text(const ParamInfo& p) {
  return p.required ? "required" : config::value_text(p, p.default_value);
}

bool unbounded(const Range& r) { return std::isinf(r.min) && r.min < 0 && std::isinf(r.max); }

std::string range_text(const ParamInfo& p) {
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

// The unit column: the SI unit a bare number is in ("N, N m" for a wrench).
std::string unit_text(const ParamInfo& p) {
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

void print_field_table(const std::vector<ParamInfo>& fields) {
  fmt::print("| field | type | unit | valid | default | meaning |\n|---|---|---|---|---|---|\n");
  for (const ParamInfo& p : fields) {
    fmt::print("| `{}` | {} | {} | {} | {} | {} |\n", p.name, param_type_name(p.type), unit_text(p),
               range_text(p), default_text(p), p.doc);
  }
}

std::string events_text(const EventSet& events) {
  std::string s;
  for (const std::string& name : event_names(events)) {
    s += (s.empty() ? "" : ", ") + name;
    if (is_fault(*event_from_name(name))) s += " (fault)";
  }
  return s.empty() ? "none" : s;
}

std::string sink_text(const PrimitiveInfo& info) {
  if (info.output == OutputKind::kSensing) return "sensing";
  return info.sink == ActionSink::kReference ? "action, summed into v_ref" : "action, summed into v_cmd";
}

void print_text(const PrimitiveInfo& info) {
  fmt::print("{} ({}): {}\n", info.type, class_name(info.primitive_class()), info.summary);
  fmt::print("  output: {}\n", sink_text(info));
  for (const PortInfo& in : info.inputs) {
    fmt::print("  input {}: {} ({})\n", in.name, in.kind == SignalKind::kSensor ? "sensor" : "action", in.doc);
  }
  for (const ParamInfo& p : info.params) {
    fmt::print("  {:<18} {:<10} {:<28} default {:<16} {}\n", p.name, param_type_name(p.type),
               range_text(p), default_text(p), p.doc);
  }
  for (const SensingInfo& s : info.sensing_outputs) {
    const auto unit = si_unit(s.quantity);
    fmt::print("  sensing {}.{}{}\n", info.type, s.name, unit.empty() ? "" : fmt::format(" [{}]", unit));
  }
  fmt::print("  events: {}\n\n", events_text(info.events));
}

void print_markdown(const PrimitiveInfo& info) {
  fmt::print("## `{}`\n\n{}. Class: {} (Table 1); output: {}.\n\n", info.type, info.summary,
             class_name(info.primitive_class()), sink_text(info));
  if (!info.inputs.empty()) {
    fmt::print("Inputs:");
    for (const PortInfo& in : info.inputs) {
      fmt::print(" `{}` ({}, {});", in.name, in.kind == SignalKind::kSensor ? "sensor" : "action", in.doc);
    }
    fmt::print("\n\n");
  }
  fmt::print("| parameter | type | valid | default | meaning |\n|---|---|---|---|---|\n");
  for (const ParamInfo& p : info.params) {
    fmt::print("| `{}` | {} | {} | {} | {} |\n", p.name, param_type_name(p.type), range_text(p),
               default_text(p), p.doc);
  }
  fmt::print("\n");
  if (!info.sensing_outputs.empty()) {
    fmt::print("Sensing outputs:");
    for (const SensingInfo& s : info.sensing_outputs) {
      const auto unit = si_unit(s.quantity);
      fmt::print(" `{}`{};", s.name, unit.empty() ? "" : fmt::format(" ({})", unit));
    }
    fmt::print("\n\n");
  }
  fmt::print("Events: {}.\n\n", events_text(info.events));
}

}  // namespace

const char* const kReferenceBegin = "<!-- generated by smp describe: do not edit by hand -->";
const char* const kReferenceEnd = "<!-- end of generated reference -->";

int describe_world_markdown() {
  fmt::print(
      "{}\n\nGenerated by `smp describe --world-markdown` from the world file's field "
      "tables (src/sim/world_config.cc): units are SI (a bare number is SI).\n\n"
      "### The top level\n\n",
      kReferenceBegin);
  print_field_table(sim::world_header_fields());
  for (const config::Section<sim::WorldConfig>& s : sim::world_sections()) {
    fmt::print("\n### `{}`: {}\n\n", s.name, s.doc);
    print_field_table(s.fields);
  }
  fmt::print("\n{}\n", kReferenceEnd);
  return 0;
}

int describe_sweep_markdown() {
  fmt::print(
      "{}\n\nGenerated by `smp describe --sweep-markdown` from the sweep file's field "
      "table (src/montecarlo/sweep_file.cc); `parameters:` is described above.\n\n",
      kReferenceBegin);
  print_field_table(montecarlo::sweep_fields());
  fmt::print("\n{}\n", kReferenceEnd);
  return 0;
}

int describe_tune_markdown() {
  fmt::print(
      "{}\n\nGenerated by `smp describe --tune-markdown` from the tune file's field tables "
      "(src/montecarlo/tune_file.cc); `search:` and `objective:` are described above.\n",
      kReferenceBegin);
  for (const montecarlo::TuneFieldSection& s : montecarlo::tune_field_sections()) {
    if (s.name.empty())
      fmt::print("\n### The top level: {}\n\n", s.doc);
    else
      fmt::print("\n### `{}`: {}\n\n", s.name, s.doc);
    print_field_table(s.fields);
  }
  fmt::print("\n{}\n", kReferenceEnd);
  return 0;
}

int describe(const std::vector<std::string>& types, bool markdown) {
  std::vector<const PrimitiveInfo*> chosen;
  for (const std::string& t : types) {
    const PrimitiveInfo* info = find_primitive(t);
    if (info == nullptr) {
      std::vector<std::string> names;
      for (const PrimitiveInfo* c : primitive_catalog()) names.emplace_back(c->type);
      fmt::print(stderr, "smp describe: error: unknown primitive type '{}'{}\n", t, did_you_mean(t, names));
      return 2;
    }
    chosen.push_back(info);
  }
  if (chosen.empty()) chosen.assign(primitive_catalog().begin(), primitive_catalog().end());
  if (markdown) {
    fmt::print("# Primitive reference\n\nGenerated by `smp describe --markdown`; units are SI "
               "(a bare number in a skill file is SI).\n\n");
  }
  for (const PrimitiveInfo* info : chosen) markdown ? print_markdown(*info) : print_text(*info);
  return 0;
}

}  // namespace smp::cli
