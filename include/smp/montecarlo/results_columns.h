#pragma once
// results.csv's columns, declared once (docs/sweeps.md): `trial`, `seed`, one column per swept
// parameter (its drawn value), then the outcome columns below, in this order. results_csv
// writes its header from this table, trial_results_of reads the cells back by these names,
// `smp sweep compare` asks for them, and the Python module types its arrays by their kind.
// Reporting only: strings and allocation are fine here.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace smp::montecarlo {

struct SweepDefinition;

// How a column's cells read.
enum class CellKind {
  kWhole,   // a whole number >= 0 (trial, seed)
  kNumber,  // a number in SI units, 17 digits; empty where there is none (NaN in Python)
  kFlag,    // 1, 0, or empty (no ground truth)
  kText,    // text, CSV-quoted when it holds a comma, a quote or a newline
  kDrawn,   // a swept parameter's value: a number, or the value as written (a grid of words)
};

struct ResultColumn {
  std::string_view name;
  CellKind kind;
};

inline constexpr std::string_view kTrialColumn = "trial";  // the trial's index in the sweep
inline constexpr std::string_view kSeedColumn = "seed";    // the trial's world seed

// After the swept parameters' columns, in file order.
inline constexpr std::array<ResultColumn, 12> kOutcomeColumns = {{
    {"result", CellKind::kText},            // success, failure, or error (the trial did not run)
    {"final_state", CellKind::kText},       // the state the skill ended in
    {"from_state", CellKind::kText},        // the state it left for that one
    {"reason", CellKind::kText},            // a final state's reason, or the fault that stopped it
    {"goal", CellKind::kText},              // the goal detection against ground truth
    {"seated", CellKind::kFlag},            // the simulator's ground truth
    {"insertion_depth_m", CellKind::kNumber},  // m, ground truth
    {"goal_time_s", CellKind::kNumber},     // s, when the goal was declared
    {"sim_time_s", CellKind::kNumber},      // s, the run's simulated time
    {"peak_force_n", CellKind::kNumber},    // N, the largest sensed force
    {"error", CellKind::kText},             // why the trial could not run
    {"rerun", CellKind::kText},             // the `smp run` command line of the trial
}};

// The header's names of a sweep's results.csv, file order.
std::vector<std::string> results_columns(const SweepDefinition& sweep);

// The kind of a column of a sweep's results.csv by name (a swept parameter's is kDrawn);
// nothing for a name that is not one of its columns.
std::optional<CellKind> column_kind(const SweepDefinition& sweep, std::string_view name);

}  // namespace smp::montecarlo
