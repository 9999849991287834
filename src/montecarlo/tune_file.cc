#include "smp/montecarlo/tune_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "smp/config/field_reader.h"
#include "smp/config/units.h"
#include "smp/config/yaml_text.h"
#include "smp/montecarlo/sampling.h"
#include "smp/montecarlo/statistics.h"
#include "tune_skill_check.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;
using config::MapEntry;
using config::ValueReader;

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::array<ParamSpec<TuneDefinition>, 4>& top_fields() {
  using P = TuneDefinition;
  static const std::array<ParamSpec<P>, 4> t{
      text("tune", &P::name, "a name for reports and the output folder", true),
      text("description", &P::description, "one line for reports"),
      text("skill", &P::skill,
           "the skill file whose parameters are searched, relative to this file", true),
      text("world", &P::world, "the world file, relative to this file (default: the skill's)"),
  };
  return t;
}

const std::array<ParamSpec<SweepDefinition>, 3>& training_fields() {
  using P = SweepDefinition;
  static const std::array<ParamSpec<P>, 3> t{
      integer("trials", &P::trials, Range::closed(1, kInf),
              "trials per evaluation (the same trials for every candidate)", true),
      uint64("seed", &P::seed, "base seed: training trial i runs with seed + i"),
      real("max_time", &P::max_time, Quantity::kTime, Range::positive(),
           "simulated time limit of each trial (a failed trial's time in the objective)"),
  };
  return t;
}

template <class P>
ParamSpec<P> required(ParamSpec<P> s) {
  s.info.required = true;
  return s;
}

// Read into a sweep's trials and seed (the held-out sweep's).
const std::array<ParamSpec<SweepDefinition>, 2>& held_out_fields() {
  using P = SweepDefinition;
  static const std::array<ParamSpec<P>, 2> t{
      integer("trials", &P::trials, Range::closed(1, kInf),
              "trials the best candidate runs at the end", true),
      required(uint64("seed", &P::seed, "base seed, its seeds disjoint from the training seeds")),
  };
  return t;
}

const std::array<ParamSpec<Constraint>, 2>& constraint_fields() {
  static const std::array<ParamSpec<Constraint>, 2> t{
      real("success", &Constraint::success, Quantity::kDimensionless, Range::closed(0, 1),
           "training success rate at least this (goal declared, part seated)"),
      integer("false_goals", &Constraint::false_goals, Range::closed(0, kInf),
              "training goals declared with the part not seated: at most this many"),
  };
  return t;
}

const std::array<ParamSpec<TuneBudget>, 2>& budget_fields() {
  static const std::array<ParamSpec<TuneBudget>, 2> t{
      integer("evaluations", &TuneBudget::evaluations, Range::closed(1, kInf),
              "candidates evaluated at most"),
      real("wall_time", &TuneBudget::wall_time, Quantity::kTime, Range::positive(),
           "wall-clock time, checked between generations"),
  };
  return t;
}

const std::array<ParamSpec<OptimizerSettings>, 4>& optimizer_fields() {
  using P = OptimizerSettings;
  static const std::array<ParamSpec<P>, 4> t{
      text("algorithm", &P::algorithm, "cmaes (pagmo2's CMA-ES)"),
      integer("population", &P::population, Range::closed(5, 10000),
              "candidates per generation (CMA-ES's lambda)"),
      uint64("seed", &P::seed, "the optimizer's random stream, below 2^32"),
      real("step", &P::step, Quantity::kDimensionless, Range::open_closed(0, 1),
           "initial step size, a fraction of each searched range"),
  };
  return t;
}

std::string resolved(const std::string& tune_file, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute()) return path;
  return (fs::path(tune_file).parent_path() / p).lexically_normal().string();
}

class TuneReader {
 public:
  TuneReader(const std::string& file, Diagnostics& d) : file_(file), d_(d), r_(file, d) {}

  std::optional<TuneDefinition> read(const YAML::Node& root) {
    TuneDefinition t;
    t.file = file_;
    std::optional<MapEntry> search, training, held_out, objective;
    config::FieldReadOptions top;
    top.what = "tune file";
    top.other_keys = {"search",     "training", "held_out", "objective",
                      "constraint", "budget",   "optimizer"};
    top.other = [&](const MapEntry& e) {
      if (e.key == "search") search = e;
      if (e.key == "training") training = e;
      if (e.key == "held_out") held_out = e;
      if (e.key == "objective") objective = e;
      if (e.key == "constraint") section(e, constraint_fields(), t.constraint);
      if (e.key == "budget") section(e, budget_fields(), t.budget);
      if (e.key == "optimizer") section(e, optimizer_fields(), t.optimizer);
    };
    const auto missing = config::read_fields(r_, root, top_fields(), t, top);
    const Location whole{file_, 0, 0};
    for (const std::string_view key : missing)
      d_.error(whole, key == "tune"
                          ? "missing 'tune: NAME'"
                          : "missing 'skill: FILE' (the skill file, relative to this file)");
    for (const auto& [entry, what] : {std::pair{&search, "search: {NAME: {low: ..., high: ...}}"},
                                      std::pair{&training, "training: {trials: N, ...}"},
                                      std::pair{&held_out, "held_out: {trials: N, seed: S}"}}) {
      if (!*entry) d_.error(whole, fmt::format("missing '{}'", what));
    }
    if (d_.has_errors()) return std::nullopt;
    t.skill = resolved(file_, t.skill);
    if (!t.world.empty()) t.world = resolved(file_, t.world);
    if (const std::string problem = folder_name_problem(t.name); !problem.empty())
      d_.error(r_.loc(root["tune"]), fmt::format("tune: '{}' {}", t.name, problem));
    if (!d_.has_errors()) check_settings(root, t);
    read_training(*training, t);
    const SweepDefinition h = read_held_out(*held_out);
    if (objective) read_objective(*objective, t.objective);
    read_search(*search, t);
    if (d_.has_errors()) return std::nullopt;
    t.held_out_trials = h.trials;
    t.held_out_seed = h.seed;
    check_seeds(*training, held_out->value, t);
    check_search_against_skill(t, d_);
    if (d_.has_errors()) return std::nullopt;
    return t;
  }

 private:
  // root[section][key] when both are there, else the section, else the root: a place for a message.
  static YAML::Node node_at(const YAML::Node& root, const char* section, const char* key) {
    const YAML::Node sec = root[section];
    if (!sec.IsMap()) return root;
    const YAML::Node k = sec[key];
    return k.IsDefined() ? k : sec;
  }

  void check_settings(const YAML::Node& root, const TuneDefinition& t) {
    if (t.optimizer.algorithm != "cmaes")
      r_.error(node_at(root, "optimizer", "algorithm"),
               fmt::format("optimizer.algorithm: '{}' is not one the tuner has: cmaes{}",
                           t.optimizer.algorithm, did_you_mean(t.optimizer.algorithm, {"cmaes"})));
    if (t.optimizer.seed > 0xffffffffULL)
      r_.error(node_at(root, "optimizer", "seed"),
               "optimizer.seed: must be below 2^32 (pagmo's CMA-ES takes 32 bits)");
    if (t.budget.evaluations < t.optimizer.population + 1)
      r_.error(
          node_at(root, "budget", "evaluations"),
          fmt::format("budget.evaluations: {} is fewer than the start and one generation "
                      "of the population's {} (at least {})",
                      t.budget.evaluations, t.optimizer.population, t.optimizer.population + 1));
  }

  template <class P, std::size_t N>
  void section(const MapEntry& e, const std::array<ParamSpec<P>, N>& table, P& p) {
    config::FieldReadOptions o;
    o.prefix = e.key;
    config::read_fields(r_, e.value, table, p, o);
  }

  void read_training(const MapEntry& e, TuneDefinition& t) {
    SweepDefinition& s = t.training;
    s.file = file_;
    config::FieldReadOptions o;
    o.prefix = "training";
    o.other_keys = {"parameters"};
    o.other = [&](const MapEntry& p) { read_swept_parameters(r_, p.value, s.parameters); };
    const auto missing = config::read_fields(r_, e.value, training_fields(), s, o);
    if (!missing.empty()) r_.error(e.key_node, "training: missing 'trials: N'");
    if (!d_.has_errors() && s.total_trials() > kMaxTrials)
      r_.error(e.key_node, "training: more than 10,000,000 trials");
  }

  SweepDefinition read_held_out(const MapEntry& e) {
    SweepDefinition h;
    config::FieldReadOptions o;
    o.prefix = "held_out";
    for (const std::string_view key : config::read_fields(r_, e.value, held_out_fields(), h, o))
      r_.error(e.key_node, key == "trials" ? "held_out: missing 'trials: N'"
                                           : "held_out: missing 'seed: S' (seeds disjoint from "
                                             "the training's)");
    return h;
  }

  // median_time, p95_time, or {time: median|p95, peak_force_weight: W s/N}.
  void read_objective(const MapEntry& e, Objective& o) {
    const std::vector<std::string> names{"median_time", "p95_time"};
    if (e.value.IsScalar()) {
      const std::string v = e.value.Scalar();
      if (v == "median_time" || v == "p95_time") {
        o.time = v == "median_time" ? TimeStatistic::kMedian : TimeStatistic::kP95;
        return;
      }
      r_.error(e.value, fmt::format("objective: '{}' is not one of {}, or {{time: median, "
                                    "peak_force_weight: 0.01 s/N}}{}",
                                    v, one_of(names), did_you_mean(v, names)));
      return;
    }
    const auto entries = r_.mapping(e.value, "objective");
    if (!entries) return;
    r_.unknown_keys(*entries, {"time", "peak_force_weight"}, "objective");
    for (const MapEntry& k : *entries) {
      if (k.key == "time") {
        const std::string v = k.value.IsScalar() ? k.value.Scalar() : "";
        if (v == "median" || v == "p95")
          o.time = v == "median" ? TimeStatistic::kMedian : TimeStatistic::kP95;
        else
          r_.error(k.value, fmt::format("objective.time: expected median or p95{}",
                                        did_you_mean(v, {"median", "p95"})));
      } else if (k.key == "peak_force_weight") {
        read_weight(k.value, o);
      }
    }
  }

  // "0.01 s/N" or a bare number (s/N).
  void read_weight(const YAML::Node& n, Objective& o) {
    std::string v = n.IsScalar() ? n.Scalar() : "";
    const std::string unit = "s/N";
    if (v.size() > unit.size() && v.compare(v.size() - unit.size(), unit.size(), unit) == 0)
      v = v.substr(0, v.size() - unit.size());
    const auto w = written_number(v);
    if (!w || w->quantity != Quantity::kDimensionless || !w->unit.empty() ||
        !std::isfinite(w->si) || w->si < 0.0) {
      r_.error(n, "objective.peak_force_weight: expected a number >= 0 in s/N ('0.01 s/N')");
      return;
    }
    o.peak_force_weight = w->si;
  }

  std::optional<WrittenNumber> bound(const YAML::Node& n, const std::string& what) {
    const auto v = n.IsScalar() ? written_number(n.Scalar()) : std::nullopt;
    if (!v || !std::isfinite(v->si)) {
      r_.error(n, fmt::format("{}: expected a number with or without a unit ('5 mm/s')", what));
      return std::nullopt;
    }
    return v;
  }

  void read_search(const MapEntry& e, TuneDefinition& t) {
    const auto entries = r_.mapping(e.value, "search");
    if (!entries) return;
    if (entries->empty()) r_.error(e.key_node, "search: names no parameter to search");
    for (const MapEntry& p : *entries) {
      const std::string what = fmt::format("search '{}'", p.key);
      if (p.key.find('.') != std::string::npos) {  // a world field (sample_trial's rule)
        r_.error(p.key_node, fmt::format("{}: a world field; only the skill's parameters are "
                                         "searched (best.yaml is the skill file): draw world "
                                         "fields in training.parameters",
                                         what));
        continue;
      }
      const auto fields = r_.mapping(p.value, what);
      if (!fields) continue;
      r_.unknown_keys(*fields, {"low", "high", "scale"}, what);
      std::optional<WrittenNumber> low, high;
      SearchedParameter s;
      s.name = p.key;
      s.where = r_.loc(p.key_node);
      bool ok = true;
      for (const MapEntry& f : *fields) {
        if (f.key == "low") ok &= (low = bound(f.value, what + ".low")).has_value();
        if (f.key == "high") ok &= (high = bound(f.value, what + ".high")).has_value();
        if (f.key == "scale") {
          const std::string v = f.value.IsScalar() ? f.value.Scalar() : "";
          if (v == "linear" || v == "log") {
            s.scale = v == "log" ? SearchScale::kLog : SearchScale::kLinear;
          } else {
            r_.error(f.value, fmt::format("{}.scale: expected linear or log{}", what,
                                          did_you_mean(v, {"linear", "log"})));
            ok = false;
          }
        }
      }
      if (!ok) continue;
      if (!low || !high) {
        r_.error(p.key_node, fmt::format("{}: expected {{low: ..., high: ...}}", what));
        continue;
      }
      if (low->quantity != high->quantity) {
        r_.error(p.key_node, fmt::format("{}: low is {}, high {}", what, a_quantity(low->quantity),
                                         a_quantity(high->quantity)));
        continue;
      }
      s.low = low->si;
      s.high = high->si;
      s.unit = low->unit;
      s.unit_scale = low->unit_scale;
      s.quantity = low->quantity;
      if (!(s.low < s.high)) {
        r_.error(p.key_node, fmt::format("{}: low ({}) must be below high ({})", what,
                                         s.text(s.low), s.text(s.high)));
        continue;
      }
      if (s.scale == SearchScale::kLog && !(s.low > 0.0)) {
        r_.error(p.key_node,
                 fmt::format("{}: a log scale needs low > 0 (low is {})", what, s.text(s.low)));
        continue;
      }
      if (std::any_of(t.training.parameters.begin(), t.training.parameters.end(),
                      [&](const SweptParameter& q) { return q.name == s.name; })) {
        r_.error(p.key_node, fmt::format("{}: also drawn in training.parameters: a parameter is "
                                         "either searched or drawn",
                                         what));
        continue;
      }
      t.search.push_back(std::move(s));
    }
  }

  // Neither range wraps past 2^64 - 1 (onto seeds 0, 1, ...), and they share no seed: the
  // held-out trials must be ones the search never saw.
  void check_seeds(const MapEntry& training, const YAML::Node& held_out, const TuneDefinition& t) {
    const SeedRange train{t.training.seed, t.training.total_trials()};
    const SeedRange held{t.held_out_seed,
                         static_cast<std::uint64_t>(t.held_out_trials) * t.training.grid_points()};
    const YAML::Node held_seed = held_out["seed"].IsDefined() ? held_out["seed"] : held_out;
    const YAML::Node train_seed =
        training.value["seed"].IsDefined() ? training.value["seed"] : training.value;
    if (train.wraps())
      r_.error(train_seed, fmt::format("training: {} trials from seed {} pass the last seed, "
                                       "2^64 - 1, and wrap onto seeds 0, 1, ...",
                                       train.count, train.first));
    if (held.wraps())
      r_.error(held_seed, fmt::format("held_out: {} trials from seed {} pass the last seed, "
                                      "2^64 - 1, and wrap onto seeds 0, 1, ... (the training "
                                      "seeds {})",
                                      held.count, held.first, train.text()));
    if (!train.wraps() && !held.wraps() && overlap(train, held))
      r_.error(held_seed,
               fmt::format("held_out: seeds {} overlap the training seeds {}: the held-out "
                           "trials must be ones the search never saw",
                           held.text(), train.text()));
  }

  std::string file_;
  Diagnostics& d_;
  ValueReader r_;
};

}  // namespace

std::string SearchedParameter::text(double si) const {
  return fmt::format("{:g}{}{}", si / unit_scale, unit.empty() ? "" : " ", unit);
}

double SearchedParameter::to_unit(double si) const {
  const double u = scale == SearchScale::kLog
                       ? (std::log(si) - std::log(low)) / (std::log(high) - std::log(low))
                       : (si - low) / (high - low);
  return std::clamp(u, 0.0, 1.0);
}

double SearchedParameter::from_unit(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  if (scale == SearchScale::kLog)
    return std::exp(std::log(low) + u * (std::log(high) - std::log(low)));
  return low + u * (high - low);
}

std::string_view time_statistic_name(TimeStatistic t) noexcept {
  return t == TimeStatistic::kMedian ? "median" : "p95";
}

SweepDefinition TuneDefinition::held_out() const {
  SweepDefinition s = training;
  s.trials = held_out_trials;
  s.seed = held_out_seed;
  return s;
}

TuneLoad load_tune_text(const std::string& text, const std::string& file) {
  TuneLoad out;
  const auto root = config::parse_yaml(text, file, out.diagnostics, "a tune file");
  if (!root) return out;
  TuneReader reader(file, out.diagnostics);
  out.tune = reader.read(*root);
  if (out.tune) {
    SweepDefinition& s = out.tune->training;
    s.name = out.tune->name;
    s.description = out.tune->description;
    s.skill = out.tune->skill;
    s.world = out.tune->world;
  }
  return out;
}

std::vector<TuneFieldSection> tune_field_sections() {
  return {
      {"", "beside search, training, held_out, objective, constraint, budget and optimizer",
       config::field_infos(top_fields())},
      {"training", "the trials every candidate runs (and `parameters:`, as a sweep file's)",
       config::field_infos(training_fields())},
      {"held_out", "the trials the best candidate runs at the end, from the same distribution",
       config::field_infos(held_out_fields())},
      {"constraint", "what a candidate must do on the training trials",
       config::field_infos(constraint_fields())},
      {"budget", "when the search stops: whichever comes first",
       config::field_infos(budget_fields())},
      {"optimizer", "pagmo2's CMA-ES", config::field_infos(optimizer_fields())},
  };
}

TuneLoad load_tune_file(const std::string& path) {
  TuneLoad r;
  const auto text = config::read_config_file(path, r.diagnostics, "a tune file");
  return text ? load_tune_text(*text, path) : r;
}

std::optional<std::size_t> trials_to_show(double success) {
  if (!(success < 1.0)) return std::nullopt;
  // n / (n + z^2) >= c from n = c z^2 / (1 - c) on; the rounding settled by the interval itself.
  const double z = 1.959963984540054;  // (wilson_interval's)
  const double guess = std::ceil(std::max(0.0, success) * z * z / (1.0 - success));
  if (guess > static_cast<double>(kMaxTrials)) return std::nullopt;
  std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(guess));
  while (n > 1 && wilson_interval(n - 1, n - 1).low >= success) --n;
  while (wilson_interval(n, n).low < success) ++n;
  return n;
}

std::vector<std::string> trial_count_warnings(const TuneDefinition& tune) {
  std::vector<std::string> out;
  const double c = tune.constraint.success;
  const std::optional<std::size_t> needed = trials_to_show(c);
  const auto check = [&](const char* what, std::size_t n) {
    const double shown = wilson_interval(n, n).low;
    if (shown >= c) return;
    out.push_back(fmt::format(
        "{} {} trials cannot show success >= {:g}: even {}/{} succeeding shows only >= {:.3g} "
        "(the low end of its 95 % Wilson interval); {}",
        what, n, c, n, n, shown,
        needed ? fmt::format("{} would show it", *needed)
               : std::string("no number of trials shows a success of 1 (ask for 0.99)")));
  };
  check("training: the", tune.training.total_trials());
  check("held_out: the", tune.held_out().total_trials());
  return out;
}

}  // namespace smp::montecarlo
