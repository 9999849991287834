#include "smp/config/value_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <limits>
#include <map>

#include "smp/config/fields.h"
#include "smp/config/units.h"
#include "smp/config/yaml_text.h"

namespace smp::config {
namespace {

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return fmt::format("a list of {}", n.size());
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Undefined: return "nothing";
  }
  return "?";
}

std::vector<std::string> names_of(const std::map<std::string, SkillParameter>& m) {
  std::vector<std::string> v;
  for (const auto& [k, _] : m) v.push_back(k);
  return v;
}

}  // namespace

Location ValueReader::loc(const YAML::Node& n) const {
  if (!lines_) return Location{file_, 0, 0};
  return alias_use_ ? *alias_use_ : at(file_, n);
}

void ValueReader::error(const YAML::Node& n, const std::string& message) {
  if (alias_use_ && lines_) {
    d_.error(*alias_use_, fmt::format("{} (the value of an alias; its anchor is at line {}, "
                                      "column {})",
                                      message, alias_anchor_->line, alias_anchor_->column));
    return;
  }
  d_.error(loc(n), message);
}

std::optional<ParamValue> ValueReader::entry_param(const YAML::Node& key_node,
                                                   const YAML::Node& value_node, const ParamInfo& p,
                                                   const std::string& what,
                                                   const ParamValue* base) {
  const YAML::Mark key = key_node.Mark(), value = value_node.Mark();
  const bool aliased = value.line >= 0 && key.line >= 0 &&
                       std::pair(value.line, value.column) < std::pair(key.line, key.column);
  if (!aliased || alias_use_) return param(value_node, p, what, base);
  alias_use_ = at(file_, key_node);
  alias_anchor_ = at(file_, value_node);
  auto v = param(value_node, p, what, base);
  alias_use_.reset();
  alias_anchor_.reset();
  return v;
}

std::optional<YAML::Node> ValueReader::resolve(const YAML::Node& n, const std::string& what,
                                               std::string& via) {
  via.clear();
  if (!n.IsScalar() || n.Tag() == "!" || n.Scalar().empty() || n.Scalar()[0] != '$') return n;
  const std::string name = n.Scalar().substr(1);
  auto it = parameters_.find(name);
  if (it == parameters_.end()) {
    error(n, fmt::format("{}: undefined skill parameter '${}'{}", what, name,
                         did_you_mean(name, names_of(parameters_))));
    return std::nullopt;
  }
  it->second.used = true;
  const Location& o = it->second.origin;
  via = it->second.override.empty()
            ? fmt::format(" (from parameter '{}' at line {})", name, o.line)
            : fmt::format(" (from {})", it->second.override);
  if (it->second.value.IsScalar() && it->second.value.Tag() != "!" &&
      it->second.value.Scalar().starts_with("$")) {
    error(n, fmt::format("{}: parameter '{}' refers to another parameter; a parameter's value "
                         "must be written out", what, name));
    return std::nullopt;
  }
  return it->second.value;
}

std::optional<double> ValueReader::quantity(const YAML::Node& n0, Quantity q, const std::string& what) {
  std::string via;
  const auto n = resolve(n0, what, via);
  if (!n) return std::nullopt;
  if (!n->IsScalar()) {
    error(n0, fmt::format("{}: expected {} such as {}, got {}{}", what, a_quantity(q),
                          example_of(q), kind_of(*n), via));
    return std::nullopt;
  }
  const QuantityParse p = parse_quantity(n->Scalar(), q);
  if (!p.error.empty()) {
    error(n0, fmt::format("{}: {}{}", what, p.error, via));
    return std::nullopt;
  }
  return p.value;
}

std::optional<bool> ValueReader::boolean(const YAML::Node& n0, const std::string& what) {
  std::string via;
  const auto n = resolve(n0, what, via);
  if (!n) return std::nullopt;
  if (n->IsScalar() && n->Tag() != "!") {
    if (n->Scalar() == "true") return true;
    if (n->Scalar() == "false") return false;
  }
  error(n0, fmt::format("{}: expected true or false, got {}{}", what, kind_of(*n), via));
  return std::nullopt;
}

std::optional<std::string> ValueReader::text(const YAML::Node& n0, const std::string& what) {
  if (!n0.IsScalar()) {
    error(n0, fmt::format("{}: expected text, got {}", what, kind_of(n0)));
    return std::nullopt;
  }
  return n0.Scalar();
}

std::optional<int> ValueReader::integer(const YAML::Node& n0, const std::string& what) {
  std::string via;
  const auto n = resolve(n0, what, via);
  if (!n) return std::nullopt;
  if (n->IsScalar()) {
    const std::string& s = n->Scalar();
    int v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc() && end == s.data() + s.size()) return v;
    if (ec == std::errc::result_out_of_range && end == s.data() + s.size()) {
      // A whole number, but too large a one: say so, not "expected a whole number".
      const bool negative = s[0] == '-';
      error(n0,
            fmt::format(
                "{}: {} is too {} a whole number (at {} {}){}", what, s,
                negative ? "small" : "large", negative ? "least" : "most",
                negative ? std::numeric_limits<int>::min() : std::numeric_limits<int>::max(), via));
      return std::nullopt;
    }
  }
  error(n0, fmt::format("{}: expected a whole number, got {}{}", what, kind_of(*n), via));
  return std::nullopt;
}

std::optional<Vec3> ValueReader::vector3(const YAML::Node& n0, Quantity q, const std::string& what,
                                         const Vec3* base) {
  std::string via;
  const auto n = resolve(n0, what, via);
  if (!n) return std::nullopt;
  if (base != nullptr && n->IsMap()) {  // {y: 1 mm}: only the components it names
    const auto entries = mapping(*n, what);
    if (!entries) return std::nullopt;
    unknown_keys(*entries, {"x", "y", "z"}, what);
    Vec3 v = *base;
    bool ok = true;
    for (const MapEntry& e : *entries) {
      const int i = e.key == "x" ? 0 : e.key == "y" ? 1 : e.key == "z" ? 2 : -1;
      if (i < 0) {
        ok = false;
        continue;
      }
      const auto x = quantity(e.value, q, what + "." + e.key);
      if (x) v[i] = *x;
      ok = ok && x.has_value();
    }
    return ok ? std::optional<Vec3>(v) : std::nullopt;
  }
  if (!n->IsSequence() || n->size() != 3) {
    const std::string of = q == Quantity::kDimensionless
                               ? std::string()
                               : fmt::format(" of {} values such as [0, 0, {}]", quantity_name(q), example_of(q));
    error(n0,
          fmt::format("{}: expected a 3-vector [x, y, z]{}{}, got {}{}", what, of,
                      base != nullptr ? " or a mapping of some of x, y, z" : "", kind_of(*n), via));
    return std::nullopt;
  }
  Vec3 v;
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto x = quantity((*n)[i], q, fmt::format("{}[{}]", what, i));
    if (x) v[static_cast<int>(i)] = *x;
    ok = ok && x.has_value();
  }
  return ok ? std::optional<Vec3>(v) : std::nullopt;
}

std::optional<Mat6> ValueReader::matrix6(const YAML::Node& n0, const std::string& what) {
  std::string via;
  const auto n = resolve(n0, what, via);
  if (!n) return std::nullopt;
  const std::string shapes =
      "a 6x6 matrix (6 rows of 6 numbers, SI), 6 diagonal entries, or {linear: [x, y, z], "
      "angular: [x, y, z]}";
  if (n->IsMap()) {
    Mat6 m = Mat6::Zero();
    bool ok = true;
    for (const auto& kv : *n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
      const bool linear = key == "linear";
      if (!linear && key != "angular") {
        error(kv.first, fmt::format("{}: unknown key '{}'; a diagonal admittance takes 'linear' and "
                                    "'angular'{}", what, key, did_you_mean(key, {"linear", "angular"})));
        ok = false;
        continue;
      }
      const auto v = vector3(kv.second, linear ? Quantity::kLinearAdmittance : Quantity::kAngularAdmittance,
                             what + "." + key);
      if (!v) {
        ok = false;
        continue;
      }
      for (int i = 0; i < 3; ++i) m(linear ? i : 3 + i, linear ? i : 3 + i) = (*v)[i];
    }
    return ok ? std::optional<Mat6>(m) : std::nullopt;
  }
  if (!n->IsSequence() || n->size() != 6) {
    error(n0, fmt::format("{}: expected {}, got {}{}", what, shapes, kind_of(*n), via));
    return std::nullopt;
  }
  Mat6 m = Mat6::Zero();
  const bool rows = (*n)[0].IsSequence();
  bool ok = true;
  for (std::size_t r = 0; r < 6; ++r) {
    const YAML::Node row = (*n)[r];
    if (!rows) {
      const Quantity q = r < 3 ? Quantity::kLinearAdmittance : Quantity::kAngularAdmittance;
      const auto x = quantity(row, q, fmt::format("{}[{}]", what, r));
      if (x) m(static_cast<int>(r), static_cast<int>(r)) = *x;
      ok = ok && x.has_value();
      continue;
    }
    if (!row.IsSequence() || row.size() != 6) {
      error(row, fmt::format("{}: row {} has {} entries; expected {}", what, r + 1,
                             row.IsSequence() ? std::to_string(row.size()) : kind_of(row), shapes));
      ok = false;
      continue;
    }
    for (std::size_t c = 0; c < 6; ++c) {
      const auto x = quantity(row[c], Quantity::kDimensionless, fmt::format("{}[{}][{}]", what, r, c));
      if (x) m(static_cast<int>(r), static_cast<int>(c)) = *x;
      ok = ok && x.has_value();
    }
  }
  return ok ? std::optional<Mat6>(m) : std::nullopt;
}

std::optional<Vec6> ValueReader::wrench6(const YAML::Node& n, const ParamInfo& p,
                                         const std::string& what, const Vec6& base) {
  const auto entries = mapping(n, what);
  if (!entries) return std::nullopt;
  unknown_keys(*entries, {"force", "torque"}, what);
  Vec6 w = base;
  bool ok = true;
  for (const MapEntry& e : *entries) {
    const bool force = e.key == "force";
    if (!force && e.key != "torque") {
      ok = false;
      continue;
    }
    const Vec3 part = force ? Vec3(base.head<3>()) : Vec3(base.tail<3>());
    const auto v =
        vector3(e.value, force ? p.quantity : p.torque_quantity, what + "." + e.key, &part);
    if (v) (force ? w.head<3>() : w.tail<3>()) = *v;
    ok = ok && v.has_value();
  }
  return ok ? std::optional<Vec6>(w) : std::nullopt;
}

std::optional<Array5> ValueReader::array5(const YAML::Node& n0, const ParamInfo& p,
                                          const std::string& what) {
  std::string via;
  const auto n = resolve(n0, what, via);
  if (!n) return std::nullopt;
  if (!n->IsSequence() || n->size() != 5) {
    std::string names;
    for (const ArrayElement& e : p.elements)
      names += (names.empty() ? "" : ", ") + std::string(e.name);
    error(n0,
          fmt::format("{}: expected the 5 numbers [{}], got {}{}", what, names, kind_of(*n), via));
    return std::nullopt;
  }
  Array5 a{};
  bool ok = true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Quantity q = i < p.elements.size() ? p.elements[i].quantity : Quantity::kDimensionless;
    const auto x = quantity((*n)[i], q, fmt::format("{}[{}]", what, i));
    if (x) a[i] = *x;
    ok = ok && x.has_value();
  }
  return ok ? std::optional<Array5>(a) : std::nullopt;
}

std::optional<std::uint64_t> ValueReader::uint64(const YAML::Node& n0, const std::string& what) {
  std::string via;
  const auto n = resolve(n0, what, via);
  if (!n) return std::nullopt;
  if (n->IsScalar()) {
    const std::string& s = n->Scalar();
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc() && end == s.data() + s.size()) return v;
    long long negative = 0;
    const auto [end2, ec2] = std::from_chars(s.data(), s.data() + s.size(), negative);
    if (ec2 == std::errc() && end2 == s.data() + s.size() && negative < 0) {
      error(n0, fmt::format("{} = {} is out of range [0, 2^64 - 1]{}", what, negative, via));
      return std::nullopt;
    }
  }
  error(n0, fmt::format("{}: expected a whole number from 0 to 2^64 - 1, got {}{}", what,
                        kind_of(*n), via));
  return std::nullopt;
}

bool ValueReader::in_range(const YAML::Node& n, const ParamInfo& p, double value,
                           const std::string& shown, const std::string& what, const std::string& via) {
  if (p.range.contains(value)) return true;
  error(n, fmt::format("{} = {} is out of range {}{}", what, shown, p.range.text(p.quantity), via));
  return false;
}

std::optional<ParamValue> ValueReader::param(const YAML::Node& n, const ParamInfo& p,
                                             const std::string& what, const ParamValue* base) {
  std::string via;
  const auto resolved = resolve(n, what, via);
  if (!resolved) return std::nullopt;
  // A value of the new kinds, checked against the table as validate() checks it.
  const auto checked = [&](auto v) -> std::optional<ParamValue> {
    if (!v) return std::nullopt;
    ParamValue value(std::in_place_type<typename decltype(v)::value_type>, *v);
    if (const auto problem = value_problem(p, value)) {
      error(n, problem->message(what) + via);
      return std::nullopt;
    }
    return value;
  };
  switch (p.type) {
    case ParamType::kWrench6: {
      const Vec6 b = base != nullptr ? std::get<Vec6>(*base) : Vec6(Vec6::Zero());
      return checked(wrench6(*resolved, p, what, b));
    }
    case ParamType::kArray5: return checked(array5(n, p, what));
    case ParamType::kUint64: return checked(uint64(n, what));
    case ParamType::kText: return checked(text(*resolved, what));
    case ParamType::kReal: {
      const auto v = quantity(n, p.quantity, what);
      if (!v || !in_range(n, p, *v, format_value(*v, p.quantity), what, via)) return std::nullopt;
      return ParamValue(*v);
    }
    case ParamType::kVector3: {
      const Vec3* b = base != nullptr ? &std::get<Vec3>(*base) : nullptr;
      const auto v = vector3(n, p.quantity, what, b);
      if (!v) return std::nullopt;
      if (!in_range(n, p, v->norm(), format_value(*v, p.quantity) + fmt::format(" (norm {:g})", v->norm()),
                    what, via)) {
        return std::nullopt;
      }
      return ParamValue(*v);
    }
    case ParamType::kMatrix6: {
      const auto m = matrix6(n, what);
      return m ? std::optional<ParamValue>(ParamValue(*m)) : std::nullopt;
    }
    case ParamType::kBoolean: {
      const auto b = boolean(n, what);
      return b ? std::optional<ParamValue>(ParamValue(*b)) : std::nullopt;
    }
    case ParamType::kInteger: {
      const auto i = integer(n, what);
      if (!i || !in_range(n, p, *i, std::to_string(*i), what, via)) return std::nullopt;
      return ParamValue(*i);
    }
    case ParamType::kChoice: {
      std::vector<std::string> choices(p.choices.begin(), p.choices.end());
      if (resolved->IsScalar()) {
        for (const std::string_view c : p.choices) {
          if (resolved->Scalar() == c) return ParamValue(c);  // points into the static table
        }
      }
      const std::string got = resolved->IsScalar() ? resolved->Scalar() : "";
      error(n, fmt::format("{}: expected {}, got {}{}{}", what, one_of(choices), kind_of(*resolved),
                           did_you_mean(got, choices), via));
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::optional<std::vector<MapEntry>> ValueReader::mapping(const YAML::Node& n, const std::string& what) {
  if (!n.IsMap()) {
    error(n, fmt::format("{}: expected a mapping of 'key: value' lines, got {}", what,
                                 n.IsSequence() ? "a list" : n.IsNull() ? "nothing" : "'" + n.Scalar() + "'"));
    return std::nullopt;
  }
  std::vector<MapEntry> entries;
  std::map<std::string, Location> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) {
      error(kv.first, fmt::format("{}: a key must be a plain name", what));
      continue;
    }
    const std::string key = kv.first.Scalar();
    auto [it, fresh] = seen.emplace(key, loc(kv.first));
    if (!fresh) {
      error(kv.first, fmt::format("{}: duplicate key '{}' (first at line {})", what, key,
                                          it->second.line));
      continue;
    }
    entries.push_back({key, kv.first, kv.second});
  }
  return entries;
}

void ValueReader::unknown_keys(const std::vector<MapEntry>& entries, const std::vector<std::string>& allowed,
                               const std::string& what) {
  for (const MapEntry& e : entries) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
    const std::string hint = did_you_mean(e.key, allowed);
    error(e.key_node, fmt::format("{}: unknown key '{}'{}", what, e.key,
                                          hint.empty() ? "; expected " + one_of(allowed) : hint));
  }
}

}  // namespace smp::config
