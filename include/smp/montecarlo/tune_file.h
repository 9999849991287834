#pragma once
// Tune files (YAML, docs/tuning.md): a skill, a world, the skill parameters to search with their
// ranges, the training trials (a sweep file's trials, seed, max_time and parameters), the
// held-out trials, the objective, the constraint, the budget and the optimizer. Errors are
// FILE:LINE:COLUMN like the skill, world and sweep files'; nothing throws for a bad file.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "smp/config/params.h"
#include "smp/diagnostics/diagnostics.h"
#include "smp/montecarlo/sweep_file.h"

namespace smp::montecarlo {

enum class SearchScale {
  kLinear,  // the range mapped linearly onto [0, 1]
  kLog,     // log(value) mapped linearly onto [0, 1] (low > 0)
};

// One skill parameter the search varies, and where the skill file writes its value.
struct SearchedParameter {
  std::string name;              // a skill parameter (`approach_speed`)
  double low = 0.0, high = 0.0;  // SI, low < high
  SearchScale scale = SearchScale::kLinear;
  std::string unit;         // the unit the tune file wrote low in ("mm/s"; empty: SI)
  double unit_scale = 1.0;  // that unit in SI (1e-3)
  Quantity quantity = Quantity::kDimensionless;
  Location where;                  // the key in the tune file
  double current = 0.0;            // SI: the skill file's own value
  std::string current_text;        // as the skill file writes it ("5 mm/s")
  Location current_at;             // where the skill file writes it
  std::size_t current_offset = 0;  // its first character's offset in the skill file's text

  std::string text(double si) const;  // in the tune file's unit: "5 mm/s"
  double to_unit(double si) const;    // SI to [0, 1] (by the scale; clamped)
  double from_unit(double u) const;  // [0, 1] to SI
};

enum class TimeStatistic { kMedian, kP95 };
std::string_view time_statistic_name(TimeStatistic t) noexcept;  // "median", "p95"

// What the search minimises over the training trials: the median or the 95th percentile of
// each trial's cost, time to success (max_time for a trial that did not succeed) plus
// peak_force_weight times its peak force.
struct Objective {
  TimeStatistic time = TimeStatistic::kMedian;
  double peak_force_weight = 0.0;  // s/N
};

// What a candidate must do on the training trials to count.
struct Constraint {
  double success = 0.99;  // success rate at least this (a goal declared and the part seated)
  int false_goals = 0;    // goals declared with the part not seated: at most this many
};

struct TuneBudget {
  int evaluations = 200;  // candidates evaluated at most (each on every training trial)
  double wall_time = std::numeric_limits<double>::infinity();  // s of wall-clock time
};

struct OptimizerSettings {
  std::string algorithm = "cmaes";  // pagmo2's CMA-ES (the only one)
  int population = 8;               // candidates per generation (CMA-ES's lambda, >= 5)
  std::uint64_t seed = 1;           // the optimizer's random stream (< 2^32)
  double step = 0.3;                // initial step size, a fraction of each range
};

struct TuneDefinition {
  std::string name;
  std::string description;
  std::string file;   // the tune file, as named
  std::string skill;  // resolved against the tune file
  std::string world;  // resolved against the tune file; empty: the skill's default world
  std::vector<SearchedParameter> search;  // file order: the decision vector's order
  // The training trials: a sweep (name, skill and world the tune's) of trials, seed, max_time
  // and parameters as the file's `training:` gives them.
  SweepDefinition training;
  int held_out_trials = 0;
  std::uint64_t held_out_seed = 0;
  Objective objective;
  Constraint constraint;
  TuneBudget budget;
  OptimizerSettings optimizer;

  // The training sweep with held_out_trials trials from held_out_seed: the same distribution.
  SweepDefinition held_out() const;
};

// The fewest trials that can show `success` at all: n trials that all succeed have a 95 % Wilson
// interval whose low end is n / (n + 1.96^2), which reaches `success` only from this n on (381
// for 0.99, 73 for 0.95); nothing for a success of 1 or more, which no number of trials shows.
std::optional<std::size_t> trials_to_show(double success);

// Warnings for a tune whose trials are too few for its constraint to mean anything: the
// training trials per evaluation, the held-out trials (each: how many there are, what all of
// them succeeding would show, how many would show the constraint).
std::vector<std::string> trial_count_warnings(const TuneDefinition& tune);

struct TuneLoad {
  std::optional<TuneDefinition> tune;  // set when there was no error
  Diagnostics diagnostics;
};

// `file` names the text in messages and is the base of relative skill and world paths. The
// skill file is read too: every searched name must be one of its numeric parameters, its
// range must hold the skill's own value, and the skill must load with each bound.
TuneLoad load_tune_text(const std::string& text, const std::string& file);
TuneLoad load_tune_file(const std::string& path);

// The tune file's field tables for its reference (docs/tuning.md): the top level ("") and the
// sections training, held_out, constraint, budget and optimizer, each with a line about it.
// `search:` and `objective:` have no table (their own forms).
struct TuneFieldSection {
  std::string_view name;  // "" for the top level
  std::string_view doc;
  std::vector<ParamInfo> fields;
};
std::vector<TuneFieldSection> tune_field_sections();

}  // namespace smp::montecarlo
