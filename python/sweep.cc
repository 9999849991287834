// smp.sweep: a sweep file's trials on several threads, as `smp sweep` runs them, with its
// results.csv by column and its summary.json as a dict.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <charconv>
#include <chrono>
#include <limits>
#include <optional>
#include <thread>

#include "bindings.h"
#include "smp/montecarlo/results_columns.h"
#include "smp/montecarlo/results_table.h"
#include "smp/montecarlo/sweep_report.h"
#include "smp/montecarlo/trial_runner.h"

namespace smp::python {
namespace {

// A column's cells as a number array, or nothing when a cell is neither a number nor empty.
std::optional<py::object> number_column(const std::vector<std::string>& cells) {
  std::vector<double> numbers;
  for (const std::string& cell : cells) {
    double v = std::numeric_limits<double>::quiet_NaN();
    const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
    if (!cell.empty() && (ec != std::errc() || end != cell.data() + cell.size())) return std::nullopt;
    numbers.push_back(v);
  }
  return number_array(numbers);
}

// One column of results.csv, typed by its kind (montecarlo/results_columns.h): trial and seed
// as integers, numbers and flags as float64 (an empty cell NaN), text as str, a drawn value as
// numbers unless a cell is not one (a grid of words).
py::object results_column(const montecarlo::SweepDefinition& sweep,
                          const montecarlo::ResultsTable& table, std::size_t c) {
  const std::string& name = table.columns[c];
  std::vector<std::string> cells;
  for (const auto& row : table.rows) cells.push_back(row[c]);
  using montecarlo::CellKind;
  const CellKind kind = montecarlo::column_kind(sweep, name).value_or(CellKind::kText);
  if (kind == CellKind::kWhole) {
    py::array_t<std::uint64_t> out(static_cast<py::ssize_t>(cells.size()));
    auto to = out.mutable_unchecked<1>();
    for (std::size_t r = 0; r < cells.size(); ++r)
      std::from_chars(cells[r].data(), cells[r].data() + cells[r].size(), to(r));
    return out;
  }
  if (kind != CellKind::kText)
    if (std::optional<py::object> numbers = number_column(cells)) return *numbers;
  return text_array(cells);
}

// shard=(K, N): the trials i with i % N == K - 1, as `smp sweep --shard K/N` runs them.
montecarlo::TrialShard shard_of(const py::object& shard, std::size_t total) {
  if (shard.is_none()) return {};
  const auto kn = shard_argument(shard);
  if (kn.first < 1 || kn.first > kn.second)
    throw py::value_error("shard: (" + std::to_string(kn.first) + ", " + std::to_string(kn.second) +
                          ") is not (K, N) with 1 <= K <= N");
  const montecarlo::TrialShard s{static_cast<std::size_t>(kn.first - 1),
                                 static_cast<std::size_t>(kn.second)};
  if (s.trials(total) == 0)
    throw py::value_error("shard: " + std::to_string(kn.first) + "/" + std::to_string(kn.second) +
                          " holds no trial: the sweep has " + std::to_string(total));
  return s;
}

py::tuple sweep(const py::object& file, const py::object& jobs_arg, const py::object& trials,
                const py::object& shard_arg) {
  const std::string path = path_text(file, "file");
  // Every argument is checked before anything is read or run.
  const long long jobs_asked = jobs_arg.is_none() ? 0 : whole_argument(jobs_arg, "jobs", 1, 1024);
  const std::optional<long long> trials_asked =
      trials.is_none() ? std::nullopt
                       : std::optional<long long>(whole_argument(
                             trials, "trials", 1, static_cast<long long>(montecarlo::kMaxTrials)));
  if (!shard_arg.is_none()) (void)shard_argument(shard_arg);
  files::FileSnapshot snapshot;  // the files read once, as `smp sweep` reads them
  montecarlo::SweepLoad loaded = montecarlo::load_sweep_file(path, &snapshot);
  raise_if_errors(loaded.diagnostics);
  montecarlo::SweepDefinition& s = *loaded.sweep;
  if (trials_asked) s.trials = static_cast<int>(*trials_asked);
  const std::size_t total = s.total_trials();
  if (const auto problem = s.trial_count_problem()) throw py::value_error("trials: " + *problem);
  const montecarlo::TrialShard shard = shard_of(shard_arg, total);
  // The first trial's values are checked before any runs, as `smp sweep` does.
  const montecarlo::TrialLoad first = montecarlo::load_trial(s, 0, &snapshot);
  if (first.error) raise_error(*first.error);
  const std::string world_path = first.trial->world_path;
  // Jobs: as asked (or every core), but no more than there are trials to run at once.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const long long asked = jobs_asked > 0 ? jobs_asked : cores;
  const int jobs =
      static_cast<int>(std::min<long long>(asked, static_cast<long long>(shard.trials(total))));

  volatile std::sig_atomic_t stop = 0;
  montecarlo::TrialRunOptions options;
  options.jobs = jobs;
  options.stop = &stop;
  options.shard = shard;
  options.files = &snapshot;
  montecarlo::TrialRun ran;
  double wall = 0.0;  // s
  run_interruptible(
      [&] {
        const auto start = std::chrono::steady_clock::now();
        ran = montecarlo::run_trials(s, options);
        wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      },
      &stop);
  if (ran.refused) raise_error(*ran.refused);
  const montecarlo::ResultsTable table = montecarlo::parse_results_csv(
      montecarlo::results_csv(s, ran.results, world_path), "results.csv");
  py::dict results;  // in results.csv's column order
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    results[py::str(table.columns[c])] = results_column(s, table, c);
  const std::string summary = montecarlo::summary_json(s, ran.results, {wall, jobs});
  return py::make_tuple(results, json_object(summary));
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def("sweep", &sweep, py::arg("file"), py::kw_only(), py::arg("jobs") = py::none(),
        py::arg("trials") = py::none(), py::arg("shard") = py::none(),
        "Runs a sweep file's trials (docs/sweeps.md) on `jobs` threads (default: every core, at "
        "most one per trial), `trials` per grid point instead of the file's, only the trials of "
        "`shard` (K, N) (i % N == K - 1), as `smp sweep` does. Returns (results, summary): "
        "results.csv's columns as {name: 1-D array} (trial "
        "and seed uint64, numbers float64 with NaN for an empty cell, text str) and "
        "summary.json's content as a dict. The GIL is released while it runs; Ctrl-C lets the "
        "running trials finish, starts no other, and raises KeyboardInterrupt.");
}

}  // namespace smp::python
