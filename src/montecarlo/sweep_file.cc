#include "smp/montecarlo/sweep_file.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "smp/config/field_reader.h"
#include "smp/config/units.h"
#include "smp/config/yaml_text.h"
#include "smp/montecarlo/sampling.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;
using config::MapEntry;
using config::ValueReader;

// A number as written, of whatever quantity its unit says ("0.5 mm": 5e-4 m, unit "mm").
struct Number {
  double si = 0.0;
  Quantity quantity = Quantity::kDimensionless;
  std::string unit;  // as written after the number; empty for a bare (SI) number
  double unit_scale = 1.0;
};

std::optional<Number> number_of(const std::string& text) {
  for (const Quantity q : kAllQuantities) {
    const QuantityParse p = parse_quantity(text, q);
    if (!p.error.empty()) continue;
    Number n{p.value, q, "", 1.0};
    std::size_t i = 0;  // the unit: what follows the number
    while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) ||
                               std::string_view("+-.eE").find(text[i]) != std::string_view::npos))
      ++i;
    while (i < text.size() && text[i] == ' ') ++i;
    n.unit = text.substr(i);
    if (!n.unit.empty()) n.unit_scale = parse_quantity("1 " + n.unit, q).value;
    return n;
  }
  return std::nullopt;
}

std::string yaml_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

class ParameterReader {
 public:
  explicit ParameterReader(ValueReader& r) : r_(r) {}

  std::optional<Distribution> read(const YAML::Node& n, const std::string& what) {
    if (!n.IsMap()) return fixed(n, what);
    const auto entries = r_.mapping(n, what);
    if (!entries) return std::nullopt;
    const std::vector<std::string> kinds{"fixed", "uniform", "normal", "grid"};
    if (entries->size() != 1) {
      r_.error(n, fmt::format("{}: expected one of {} (e.g. '{{uniform: [-1 mm, 1 mm]}}'), or a "
                              "value", what, one_of(kinds)));
      return std::nullopt;
    }
    const MapEntry& e = entries->front();
    const std::string inner = what + ": " + e.key;
    if (e.key == "fixed") return fixed(e.value, inner);
    if (e.key == "uniform") return uniform(e.value, inner);
    if (e.key == "normal") return normal(e.value, inner);
    if (e.key == "grid") return grid(e.value, inner);
    r_.error(e.key_node, fmt::format("{}: unknown distribution '{}', expected {}{}", what, e.key,
                                     one_of(kinds), did_you_mean(e.key, kinds)));
    return std::nullopt;
  }

 private:
  std::optional<Number> number(const YAML::Node& n, const std::string& what) {
    const auto v = n.IsScalar() ? number_of(n.Scalar()) : std::nullopt;
    if (!v) r_.error(n, fmt::format("{}: expected a number with or without a unit ('0.5 mm')", what));
    return v;
  }

  // Every number of one distribution must be of one quantity; the first one's unit is shown.
  bool same_quantity(const std::vector<std::pair<YAML::Node, Number>>& numbers, Distribution& d,
                     const std::string& what) {
    for (const auto& [node, n] : numbers) {
      if (n.quantity != numbers.front().second.quantity) {
        r_.error(node, fmt::format("{}: '{}' is {}, '{}' {}", what, node.Scalar(),
                                   a_quantity(n.quantity), numbers.front().first.Scalar(),
                                   a_quantity(numbers.front().second.quantity)));
        return false;
      }
    }
    if (!numbers.empty()) {
      d.unit = numbers.front().second.unit;
      d.unit_scale = numbers.front().second.unit_scale;
    }
    return true;
  }

  std::optional<Distribution> fixed(const YAML::Node& n, const std::string&) {
    Distribution d;
    d.kind = DistributionKind::kFixed;
    d.values = {yaml_text(n)};
    const auto v = n.IsScalar() ? number_of(n.Scalar()) : std::nullopt;
    d.numbers = {v ? v->si : std::numeric_limits<double>::quiet_NaN()};
    if (v) d.unit = v->unit, d.unit_scale = v->unit_scale;
    return d;
  }

  std::optional<Distribution> uniform(const YAML::Node& n, const std::string& what) {
    if (!n.IsSequence() || n.size() != 2) {
      r_.error(n, fmt::format("{}: expected [low, high]", what));
      return std::nullopt;
    }
    const auto low = number(n[0], what), high = number(n[1], what);
    if (!low || !high) return std::nullopt;
    Distribution d;
    d.kind = DistributionKind::kUniform;
    if (!same_quantity({{n[0], *low}, {n[1], *high}}, d, what)) return std::nullopt;
    d.low = low->si;
    d.high = high->si;
    if (!(d.low < d.high)) {
      r_.error(n, fmt::format("{}: low must be below high", what));
      return std::nullopt;
    }
    return d;
  }

  std::optional<Distribution> normal(const YAML::Node& n, const std::string& what) {
    const auto entries = r_.mapping(n, what);
    if (!entries) {
      return std::nullopt;
    }
    r_.unknown_keys(*entries, {"mean", "std"}, what);
    std::optional<std::pair<YAML::Node, Number>> mean, sd;
    for (const MapEntry& e : *entries) {
      if (e.key != "mean" && e.key != "std") continue;
      const auto v = number(e.value, what + "." + e.key);
      if (!v) return std::nullopt;
      (e.key == "mean" ? mean : sd) = std::make_pair(e.value, *v);
    }
    if (!mean || !sd) {
      r_.error(n, fmt::format("{}: expected {{mean: ..., std: ...}}", what));
      return std::nullopt;
    }
    Distribution d;
    d.kind = DistributionKind::kNormal;
    if (!same_quantity({*mean, *sd}, d, what)) return std::nullopt;
    d.mean = mean->second.si;
    d.std = sd->second.si;
    if (!(d.std > 0.0)) {
      r_.error(sd->first, fmt::format("{}.std: must be > 0", what));
      return std::nullopt;
    }
    return d;
  }

  std::optional<Distribution> grid(const YAML::Node& n, const std::string& what) {
    if (!n.IsSequence() || n.size() == 0) {
      r_.error(n, fmt::format("{}: expected a list of values, e.g. [0.1 mm, 0.2 mm]", what));
      return std::nullopt;
    }
    Distribution d;
    d.kind = DistributionKind::kGrid;
    std::vector<std::pair<YAML::Node, Number>> numbers;
    for (const YAML::Node& v : n) {
      d.values.push_back(yaml_text(v));
      const auto x = v.IsScalar() ? number_of(v.Scalar()) : std::nullopt;
      d.numbers.push_back(x ? x->si : std::numeric_limits<double>::quiet_NaN());
      if (x) numbers.emplace_back(v, *x);
    }
    if (!same_quantity(numbers, d, what)) return std::nullopt;
    return d;
  }

  ValueReader& r_;
};

std::string resolved(const std::string& sweep_file, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute()) return path;
  return (fs::path(sweep_file).parent_path() / p).lexically_normal().string();
}

const std::array<ParamSpec<SweepDefinition>, 7>& top_fields() {
  using P = SweepDefinition;
  static const std::array<ParamSpec<P>, 7> t{
      text("sweep", &P::name, "a name for reports", true),
      text("description", &P::description, "one line for reports"),
      text("skill", &P::skill, "the skill file, relative to this file", true),
      text("world", &P::world, "the world file, relative to this file (default: the skill's)"),
      integer("trials", &P::trials, Range::closed(1, std::numeric_limits<double>::infinity()),
              "per grid point (without a grid: in all)", true),
      uint64("seed", &P::seed, "base seed: trial i runs with seed + i"),
      real("max_time", &P::max_time, Quantity::kTime, Range::positive(),
           "simulated time limit of each trial"),
  };
  return t;
}

// What the file must say for each required key.
std::string missing_text(std::string_view key) {
  if (key == "sweep") return "missing 'sweep: NAME'";
  if (key == "skill") return "missing 'skill: FILE' (the skill file, relative to this file)";
  return "missing 'trials: N'";
}

}  // namespace

std::string_view distribution_name(DistributionKind k) noexcept {
  switch (k) {
    case DistributionKind::kFixed: return "fixed";
    case DistributionKind::kUniform: return "uniform";
    case DistributionKind::kNormal: return "normal";
    case DistributionKind::kGrid: return "grid";
  }
  return "?";
}

std::size_t SweepDefinition::grid_points() const {
  std::size_t n = 1;
  for (const SweptParameter& p : parameters)
    if (p.distribution.kind == DistributionKind::kGrid) n *= p.distribution.values.size();
  return n;
}

std::size_t SweepDefinition::total_trials() const {
  return static_cast<std::size_t>(trials) * grid_points();
}

std::optional<std::string> SweepDefinition::trial_count_problem() const {
  const std::size_t total = total_trials();
  if (total > kMaxTrials)
    return fmt::format("{} trials with the {} grid points, more than {}", total, grid_points(),
                       kMaxTrials);
  if (SeedRange{seed, total}.wraps())
    return fmt::format("{} trials from seed {}, past the last seed 2^64 - 1 (they would wrap "
                       "onto seeds 0, 1, ...)", total, seed);
  return std::nullopt;
}

SweepLoad load_sweep_text(const std::string& text, const std::string& file) {
  SweepLoad out;
  Diagnostics& d = out.diagnostics;
  const auto root = config::parse_yaml(text, file, d, "a sweep file");
  if (!root) return out;
  ValueReader r(file, d);
  SweepDefinition s;
  s.file = file;
  config::FieldReadOptions top;
  top.what = "sweep file";
  top.other_keys = {"parameters"};
  top.other = [&](const MapEntry& e) { read_swept_parameters(r, e.value, s.parameters); };
  const auto missing = config::read_fields(r, *root, top_fields(), s, top);
  if (!s.skill.empty()) s.skill = resolved(file, s.skill);
  if (!s.world.empty()) s.world = resolved(file, s.world);
  const Location whole{file, 0, 0};
  for (const std::string_view key : missing) {
    if (!d.has_errors()) d.error(whole, missing_text(key));
  }
  if (!d.has_errors() && s.total_trials() > kMaxTrials) d.error(whole, "more than 10,000,000 trials");
  if (!d.has_errors() && SeedRange{s.seed, s.total_trials()}.wraps())
    d.error(r.loc((*root)["seed"]),
            fmt::format("seed: {} trials from seed {} pass the last seed, 2^64 - 1, and would "
                        "wrap onto seeds 0, 1, ...",
                        s.total_trials(), s.seed));
  if (!d.has_errors()) {
    if (const std::string problem = folder_name_problem(s.name); !problem.empty())
      d.error(r.loc((*root)["sweep"]), fmt::format("sweep: '{}' {}", s.name, problem));
  }
  if (d.has_errors()) return out;
  out.sweep = std::move(s);
  return out;
}

std::string folder_name_problem(const std::string& name) {
  if (name.empty()) return "is empty: it names the output folder";
  if (name.find_first_of("/\\") != std::string::npos || name == "." || name.find("..") != std::string::npos)
    return "names the output folder runs/NAME-<time>: no '/', '\\' or '..' in it";
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20) return "has a control character: it names the output folder";
  return "";
}

std::optional<WrittenNumber> written_number(const std::string& text) {
  const auto n = number_of(text);
  if (!n) return std::nullopt;
  return WrittenNumber{n->si, n->quantity, n->unit, n->unit_scale};
}

void read_swept_parameters(ValueReader& r, const YAML::Node& n, std::vector<SweptParameter>& out) {
  const auto entries = r.mapping(n, "parameters");
  if (!entries) return;
  ParameterReader parameters(r);
  for (const MapEntry& p : *entries) {
    auto dist = parameters.read(p.value, fmt::format("parameter '{}'", p.key));
    if (!dist) continue;
    out.push_back(
        {p.key, p.key.find('.') != std::string::npos, std::move(*dist), r.loc(p.key_node)});
  }
}

std::vector<ParamInfo> sweep_fields() { return config::field_infos(top_fields()); }

SweepLoad load_sweep_file(const std::string& path, files::FileSnapshot* snapshot) {
  SweepLoad r;
  const auto text = config::read_config_file(path, r.diagnostics, "a sweep file", snapshot);
  return text ? load_sweep_text(*text, path) : r;
}

}  // namespace smp::montecarlo
