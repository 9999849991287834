#pragma once
// Typed, unit-carrying field descriptions. A configuration struct (a primitive's Params, a world
// file's section, the supervisor's limits, a sweep file) is described once by a table of
// ParamSpec<Struct>; the same table checks the struct and tells a reader (without building
// anything) each field's type, quantity, range, default and meaning. smp/config/fields.h checks a
// whole struct against its table; smp/config/field_reader.h reads one from YAML.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>

#include "smp/config/quantity.h"
#include "smp/spatial/types.h"

namespace smp {

// Thrown at construction (setup phase only) when a parameter is invalid.
class ParamError : public std::invalid_argument {
 public:
  ParamError(std::string type, std::string param, std::string message)
      : std::invalid_argument(type + ": parameter '" + param + "' " + message),
        type_(std::move(type)), param_(std::move(param)), detail_(std::move(message)) {}
  const std::string& type() const noexcept { return type_; }    // primitive type, "dither"
  const std::string& param() const noexcept { return param_; }  // parameter name, "frequency"
  const std::string& detail() const noexcept { return detail_; }  // "= -1 Hz is out of range ..."

 private:
  std::string type_, param_, detail_;
};

// An interval of valid values; for a 3-vector it bounds the vector's norm.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // true: min itself is excluded
  bool max_open = false;

  static constexpr Range any() { return {}; }
  static constexpr Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static constexpr Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }

  bool contains(double x) const noexcept {
    if (std::isnan(x)) return false;
    const bool above = min_open ? x > min : x >= min;
    const bool below = max_open ? x < max : x <= max;
    return above && below;
  }
  std::string text(Quantity q) const;  // "(0, 1] m/s"
};

enum class ParamType {
  kReal,
  kVector3,
  kMatrix6,
  kBoolean,
  kInteger,
  kChoice,
  kWrench6,  // a Vec6 [f; tau] written {force: [x, y, z], torque: [x, y, z]}
  kArray5,   // 5 numbers, each with its own name, quantity and range (MuJoCo's solimp)
  kUint64,   // a whole number >= 0 up to 2^64 - 1 (a seed)
  kText,     // a string
};
std::string_view param_type_name(ParamType t) noexcept;

// Names of an enum's values as written in a skill file; specialised next to each enum.
template <class E>
struct ChoiceNames;

using Array5 = std::array<double, 5>;

// A parameter value before it is put into a Params struct (what a loader produces). A choice is
// the string_view of its name in the static table; text is a std::string.
using ParamValue = std::variant<double, Vec3, Mat6, bool, int, std::string_view, Vec6, Array5,
                                std::uint64_t, std::string>;

// One of a kArray5 field's numbers: its name ("width"), quantity and range.
struct ArrayElement {
  std::string_view name;
  Quantity quantity = Quantity::kDimensionless;
  Range range;
};

// What a loader needs to know about one parameter; no reference to any Params type.
struct ParamInfo {
  std::string_view name;
  ParamType type = ParamType::kReal;
  Quantity quantity = Quantity::kDimensionless;
  Range range;                                  // value (real, integer) or norm (vector3)
  std::span<const std::string_view> choices;    // kChoice only, in enum order
  bool required = false;                        // no default: the file must give it
  std::string_view doc;                         // one line, for `smp describe` and errors
  ParamValue default_value;                     // the Params struct's default (SI)
  // kWrench6: `quantity` is the force part's, this the torque part's; `range` bounds each
  // component (not the norm).
  Quantity torque_quantity = Quantity::kDimensionless;
  std::span<const ArrayElement> elements;  // kArray5 only, one per number
};

template <class P>
struct ChoiceField {
  int (*get)(const P&);
  void (*set)(P&, int);
};

template <class P>
using ParamField =
    std::variant<double P::*, Vec3 P::*, Mat6 P::*, bool P::*, int P::*, ChoiceField<P>, Vec6 P::*,
                 Array5 P::*, std::uint64_t P::*, std::string P::*>;

template <class P>
struct ParamSpec {
  ParamInfo info;
  ParamField<P> field;
};

// --- table builders -------------------------------------------------------------------------
template <class P>
ParamSpec<P> real(std::string_view name, double P::*field, Quantity q, Range r, std::string_view doc,
                  bool required = false) {
  return {{name, ParamType::kReal, q, r, {}, required, doc, P{}.*field, {}, {}}, field};
}
template <class P>
ParamSpec<P> vector3(std::string_view name, Vec3 P::*field, Quantity q, Range norm,
                     std::string_view doc, bool required = false) {
  return {{name, ParamType::kVector3, q, norm, {}, required, doc, P{}.*field, {}, {}}, field};
}
// A 6x6 matrix mapping a wrench [f; tau] to a twist [v; w]; its entries carry the block units
// (m/s)/N, (m/s)/(N m), (rad/s)/N, (rad/s)/(N m). Checked finite here; the owner checks more.
template <class P>
ParamSpec<P> matrix6(std::string_view name, Mat6 P::*field, std::string_view doc) {
  return {
      {name, ParamType::kMatrix6, Quantity::kDimensionless, {}, {}, false, doc, P{}.*field, {}, {}},
      field};
}
template <class P>
ParamSpec<P> boolean(std::string_view name, bool P::*field, std::string_view doc) {
  return {
      {name, ParamType::kBoolean, Quantity::kDimensionless, {}, {}, false, doc, P{}.*field, {}, {}},
      field};
}
template <class P>
ParamSpec<P> integer(std::string_view name, int P::*field, Range r, std::string_view doc) {
  return {
      {name, ParamType::kInteger, Quantity::kDimensionless, r, {}, false, doc, P{}.*field, {}, {}},
      field};
}

// A wrench-shaped field: `force` is its first 3 components' quantity, `torque` the last 3's;
// `each` bounds every component.
template <class P>
ParamSpec<P> wrench6(std::string_view name, Vec6 P::*field, Quantity force, Quantity torque,
                     Range each, std::string_view doc) {
  ParamInfo info{name, ParamType::kWrench6, force, each, {}, false, doc, P{}.*field, {}, {}};
  info.torque_quantity = torque;
  return {info, field};
}
// 5 numbers described one by one by `elements` (static storage).
template <class P>
ParamSpec<P> array5(std::string_view name, Array5 P::*field,
                    const std::array<ArrayElement, 5>& elements, std::string_view doc) {
  ParamInfo info{
      name, ParamType::kArray5, Quantity::kDimensionless, {}, {}, false, doc, P{}.*field, {}, {}};
  info.elements = elements;
  return {info, field};
}
template <class P>
ParamSpec<P> uint64(std::string_view name, std::uint64_t P::*field, std::string_view doc) {
  return {{name,
           ParamType::kUint64,
           Quantity::kDimensionless,
           Range::non_negative(),
           {},
           false,
           doc,
           P{}.*field,
           {},
           {}},
          field};
}
template <class P>
ParamSpec<P> text(std::string_view name, std::string P::*field, std::string_view doc,
                  bool required = false) {
  return {
      {name, ParamType::kText, Quantity::kDimensionless, {}, {}, required, doc, P{}.*field, {}, {}},
      field};
}
// integer() with a required flag (a file must give it).
template <class P>
ParamSpec<P> integer(std::string_view name, int P::*field, Range r, std::string_view doc,
                     bool required) {
  ParamSpec<P> s = integer(name, field, r, doc);
  s.info.required = required;
  return s;
}

template <class M>
struct MemberTraits;
template <class P, class E>
struct MemberTraits<E P::*> {
  using Owner = P;
  using Value = E;
};

// choice<&Params::frame>("frame", "doc"): an enum parameter written by name in a file.
template <auto Member>
auto choice(std::string_view name, std::string_view doc) {
  using P = typename MemberTraits<decltype(Member)>::Owner;
  using E = typename MemberTraits<decltype(Member)>::Value;
  const auto& names = ChoiceNames<E>::names;
  ChoiceField<P> f{[](const P& p) { return static_cast<int>(p.*Member); },
                   [](P& p, int v) { p.*Member = static_cast<E>(v); }};
  return ParamSpec<P>{{name,
                       ParamType::kChoice,
                       Quantity::kDimensionless,
                       Range::closed(0, static_cast<double>(names.size() - 1)),
                       std::span<const std::string_view>(names),
                       false,
                       doc,
                       names[static_cast<std::size_t>(P{}.*Member)],
                       {},
                       {}},
                      f};
}

// --- values as text -------------------------------------------------------------------------
std::string format_value(double v, Quantity q);
std::string format_value(const Vec3& v, Quantity q);

// (Checking a struct against its table: smp/config/fields.h, one checker for readers and
// constructors alike.)

// Puts a loader's value into p. Throws ParamError if the value's type does not fit the field.
template <class P>
void assign(std::string_view type, const ParamSpec<P>& s, const ParamValue& v, P& p) {
  std::visit(
      [&](const auto& field) {
        using F = std::decay_t<decltype(field)>;
        auto fail = [&] {
          throw ParamError(std::string(type), std::string(s.info.name),
                           "expects a " + std::string(param_type_name(s.info.type)));
        };
        if constexpr (std::is_same_v<F, double P::*>) {
          if (!std::holds_alternative<double>(v)) fail();
          p.*field = std::get<double>(v);
        } else if constexpr (std::is_same_v<F, Vec3 P::*>) {
          if (!std::holds_alternative<Vec3>(v)) fail();
          p.*field = std::get<Vec3>(v);
        } else if constexpr (std::is_same_v<F, Mat6 P::*>) {
          if (!std::holds_alternative<Mat6>(v)) fail();
          p.*field = std::get<Mat6>(v);
        } else if constexpr (std::is_same_v<F, bool P::*>) {
          if (!std::holds_alternative<bool>(v)) fail();
          p.*field = std::get<bool>(v);
        } else if constexpr (std::is_same_v<F, int P::*>) {
          if (!std::holds_alternative<int>(v)) fail();
          p.*field = std::get<int>(v);
        } else if constexpr (std::is_same_v<F, Vec6 P::*>) {
          if (!std::holds_alternative<Vec6>(v)) fail();
          p.*field = std::get<Vec6>(v);
        } else if constexpr (std::is_same_v<F, Array5 P::*>) {
          if (!std::holds_alternative<Array5>(v)) fail();
          p.*field = std::get<Array5>(v);
        } else if constexpr (std::is_same_v<F, std::uint64_t P::*>) {
          if (!std::holds_alternative<std::uint64_t>(v)) fail();
          p.*field = std::get<std::uint64_t>(v);
        } else if constexpr (std::is_same_v<F, std::string P::*>) {
          if (!std::holds_alternative<std::string>(v)) fail();
          p.*field = std::get<std::string>(v);
        } else {
          static_assert(std::is_same_v<F, ChoiceField<P>>);
          if (!std::holds_alternative<std::string_view>(v)) fail();
          const auto name = std::get<std::string_view>(v);
          for (std::size_t i = 0; i < s.info.choices.size(); ++i) {
            if (s.info.choices[i] == name) return field.set(p, static_cast<int>(i));
          }
          fail();
        }
      },
      s.field);
}

}  // namespace smp
