#pragma once
// Sweep files (YAML, docs/sweeps.md): a skill, a world, a number of trials, a base seed and a
// distribution over any skill parameter (`entry_depth`) or world field by its dotted name
// (`connector.clearance`, `start.position_error.x`). Errors are FILE:LINE:COLUMN like the skill
// and world files'; nothing throws for a bad file.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "smp/config/params.h"
#include "smp/config/value_reader.h"
#include "smp/diagnostics/diagnostics.h"
#include "smp/files/file_snapshot.h"

namespace smp::montecarlo {

enum class DistributionKind {
  kFixed,    // one value, every trial
  kUniform,  // uniform in [low, high]
  kNormal,   // normal(mean, std)
  kGrid,     // each value in turn (several grids: every combination)
};

struct Distribution {
  DistributionKind kind = DistributionKind::kFixed;
  // fixed and grid: the values as written (YAML text, e.g. "0.2 mm", "true", "db25") and their
  // SI numbers (NaN for a value that is not a number, such as a boolean or a name)
  std::vector<std::string> values;
  std::vector<double> numbers;
  double low = 0.0, high = 0.0;  // uniform, SI
  double mean = 0.0, std = 0.0;  // normal, SI
  // The unit the file wrote the numbers in ("mm"), for tables and plots, and its size in SI
  // (1e-3); empty and 1 for SI or non-numeric values.
  std::string unit;
  double unit_scale = 1.0;
};

struct SweptParameter {
  std::string name;    // dotted: a world field; else a skill parameter
  bool world = false;  // name has a dot
  Distribution distribution;
  Location where;      // the key in the sweep file
};

// The most trials a sweep may have (trials * grid points), from the file or --trials.
inline constexpr std::size_t kMaxTrials = 10'000'000;

// Empty when `name` can name an output folder (runs/NAME-<timestamp>): not empty, no path
// separator, no "..", no control character; else what is wrong with it.
std::string folder_name_problem(const std::string& name);

struct SweepDefinition {
  std::string name;
  std::string description;
  std::string file;          // the sweep file, as named
  std::string skill;         // path of the skill file (relative ones resolved against the sweep file)
  std::string world;         // path of the world file; empty: the skill's default world
  int trials = 0;            // per grid point (without a grid: in all)
  std::uint64_t seed = 1;    // base seed: trial i runs with seed + i
  double max_time = 60.0;    // s, simulated, per trial
  std::vector<SweptParameter> parameters;  // file order

  std::size_t grid_points() const;   // product of the grids' sizes (1 without a grid)
  std::size_t total_trials() const;  // trials * grid_points()
  // Nothing when the trials can run: at most kMaxTrials, seeds that do not wrap past 2^64 - 1;
  // else why not ("10 trials from seed ..., past the last seed ..."), for a --trials or trials=
  // that changed them after the file was read (the file's own are checked at their key).
  std::optional<std::string> trial_count_problem() const;
};

struct SweepLoad {
  std::optional<SweepDefinition> sweep;  // set when there was no error
  Diagnostics diagnostics;
};

// `file` names the text in messages and is the base of relative skill and world paths.
SweepLoad load_sweep_text(const std::string& text, const std::string& file);
// From the snapshot's text when one is given (files/file_snapshot.h).
SweepLoad load_sweep_file(const std::string& path, files::FileSnapshot* snapshot = nullptr);

// The sweep file's top-level keys beside `parameters:` (name, unit, range, default, meaning).
std::vector<ParamInfo> sweep_fields();

std::string_view distribution_name(DistributionKind k) noexcept;  // "fixed", "uniform", ...

// A number as written, of whatever quantity its unit says ("0.5 mm": 5e-4 m, unit "mm"; the
// first quantity whose units parse it); nothing when it is not a number with a known unit.
struct WrittenNumber {
  double si = 0.0;
  Quantity quantity = Quantity::kDimensionless;
  std::string unit;         // as written after the number; empty for a bare (SI) number
  double unit_scale = 1.0;  // the unit in SI (1e-3 for mm)
};
std::optional<WrittenNumber> written_number(const std::string& text);

// A `parameters:` mapping as a sweep file has it (a tune file's `training:` has one too), read
// into `out` in file order; its problems are diagnostics of r.
void read_swept_parameters(config::ValueReader& r, const YAML::Node& n,
                           std::vector<SweptParameter>& out);

}  // namespace smp::montecarlo
