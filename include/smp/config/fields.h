#pragma once
// A configuration struct checked against its field table (smp/config/params.h), without
// YAML: every field's value finite and in its range, as the message a file reader (at the
// field's node) and a validate() (in its exception) both report. Setup phase only.
#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "smp/config/params.h"

namespace YAML {
class Node;
}

namespace smp::config {

class ValueReader;
struct FieldReadOptions;

// What is wrong with one value: `where` within it ("", ".torque[1]", "[2] (width)") and the rest
// of the message ("= -1 N is out of range (0, inf) N").
struct ValueProblem {
  std::string where;
  std::string detail;
  std::string message(std::string_view what) const;  // "grasp.slip_force = -1 N is out of ..."
};

// Nothing when `value` fits `info`: every number finite, a real or an integer (and each
// component of a wrench, each of 5 numbers) in its range, a 3-vector's norm in its range, a
// choice one of its names.
std::optional<ValueProblem> value_problem(const ParamInfo& info, const ParamValue& value);

// One broken rule: the dotted field it belongs to, and the whole message.
struct FieldProblem {
  std::string field;    // "grasp.slip_force"
  std::string message;  // "grasp.slip_force = -1 N is out of range (0, inf) N"
};

// The value of the field `s` of p, as a reader would produce it.
template <class P>
ParamValue field_value(const ParamSpec<P>& s, const P& p) {
  return std::visit(
      [&](const auto& field) -> ParamValue {
        using F = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<F, ChoiceField<P>>) {
          const int i = field.get(p);
          if (i < 0 || static_cast<std::size_t>(i) >= s.info.choices.size()) return i;
          return s.info.choices[static_cast<std::size_t>(i)];
        } else {
          return ParamValue(std::in_place_type<std::decay_t<decltype(p.*field)>>, p.*field);
        }
      },
      s.field);
}

// "connector.clearance" from "connector" and "clearance"; just the name without a prefix.
std::string dotted(std::string_view prefix, std::string_view name);

// The first field of p, in table order, that does not fit its table.
template <class P, std::size_t N>
std::optional<FieldProblem> check_fields(std::string_view prefix,
                                         const std::array<ParamSpec<P>, N>& table, const P& p) {
  for (const ParamSpec<P>& s : table) {
    const std::string name = dotted(prefix, s.info.name);
    if (const auto problem = value_problem(s.info, field_value(s, p))) {
      return FieldProblem{name, problem->message(name)};
    }
  }
  return std::nullopt;
}

// A constructor's check (a primitive's Params): the first field of p, in table order, that does
// not fit its table, as value_problem finds it for a file reader.
// @throw ParamError(type, the field's name, "[where] = value is ...").
template <class P>
void validate_fields(std::string_view type, std::span<const ParamSpec<P>> table, const P& p) {
  for (const ParamSpec<P>& s : table) {
    if (const auto problem = value_problem(s.info, field_value(s, p))) {
      throw ParamError(std::string(type), std::string(s.info.name),
                       problem->where.empty() ? problem->detail
                                              : problem->where + " " + problem->detail);
    }
  }
}

// Every field's description, in table order (for docs and `smp describe`).
template <class P, std::size_t N>
std::vector<ParamInfo> field_infos(const std::array<ParamSpec<P>, N>& table) {
  std::vector<ParamInfo> v;
  v.reserve(N);
  for (const ParamSpec<P>& s : table) v.push_back(s.info);
  return v;
}

// A section of a file: a mapping read into one member struct of W by that struct's table (the
// world file's `connector:` into WorldConfig::connector). section() builds one.
template <class W>
struct Section {
  std::string_view name;          // its key: "connector"
  std::string_view doc;           // one line, for the docs
  std::vector<ParamInfo> fields;  // its table's descriptions
  // Reads the mapping into w's member (smp/config/field_reader.h has read_fields()).
  std::function<void(ValueReader&, const YAML::Node&, W&, const FieldReadOptions&)> read;
  std::function<std::optional<FieldProblem>(const W&)> check;  // check_fields on w's member
};

// A value as the docs show it: "0.2 mm" -> "0.0002 m", "[0, 0, 0.01] m", "{force: [0, 0, 0] N,
// torque: [0, 0, 0] N m}", "[0.95, 0.99, 0.0001 m, 0.5, 2]", "true", "de9", "'name'".
std::string value_text(const ParamInfo& info, const ParamValue& value);

}  // namespace smp::config
