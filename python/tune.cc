// smp.tune: a tune file's search (docs/tuning.md) as `smp tune` makes it, into the same folder
// and files, with tune.csv by column and summary.json as a dict.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <thread>

#include "bindings.h"
#include "smp/montecarlo/results_table.h"
#include "smp/montecarlo/tune_overrides.h"
#include "smp/montecarlo/tune_run.h"

namespace smp::python {
namespace {

using montecarlo::CandidateScore;

// tune.csv's columns of whole numbers (int64) and of 0/1 (bool); key is text, the rest float64.
const std::set<std::string> kCountColumns = {"generation", "index",       "trials",
                                             "successes",  "false_goals", "errors"};

// One column of tune.csv as a 1-D array.
py::object tune_column(const montecarlo::ResultsTable& table, std::size_t c) {
  const std::string& name = table.columns[c];
  std::vector<std::string> cells;
  for (const auto& row : table.rows) cells.push_back(row[c]);
  if (name == "key") return text_array(cells);
  std::vector<double> numbers;
  for (const std::string& cell : cells) {
    double v = std::numeric_limits<double>::quiet_NaN();
    std::from_chars(cell.data(), cell.data() + cell.size(), v);
    numbers.push_back(v);
  }
  if (kCountColumns.count(name) != 0) {
    py::array_t<std::int64_t> out(static_cast<py::ssize_t>(numbers.size()));
    auto to = out.mutable_unchecked<1>();
    for (std::size_t r = 0; r < numbers.size(); ++r) to(r) = std::llround(numbers[r]);
    return out;
  }
  if (name == "feasible") {
    py::array_t<bool> out(static_cast<py::ssize_t>(numbers.size()));
    auto to = out.mutable_unchecked<1>();
    for (std::size_t r = 0; r < numbers.size(); ++r) to(r) = numbers[r] != 0.0;
    return out;
  }
  return number_array(numbers);
}

// A candidate's score under tune.csv's column names (times in s, force in N).
py::dict score_dict(const CandidateScore& c) {
  py::dict d;
  d["trials"] = c.trials;
  d["successes"] = c.successes;
  d["false_goals"] = c.false_goals;
  d["errors"] = c.errors;
  d["median_time_s"] = c.median_time;
  d["p95_time_s"] = c.p95_time;
  d["peak_force_n"] = c.peak_force;
  d["objective_s"] = c.objective;
  d["feasible"] = c.feasible;
  d["fitness"] = c.fitness;
  return d;
}

py::dict progress_dict(const montecarlo::TuneProgress& p, const montecarlo::TuneDefinition& t) {
  py::dict d;
  d["generation"] = p.generation;
  d["evaluations"] = p.evaluations;
  d["budget"] = t.budget.evaluations;
  d["from_resume"] = p.from_cache;
  d["wall_time_s"] = p.wall_s;
  d["best"] = p.best ? py::object(score_dict(*p.best)) : py::object(py::none());
  d["feasible"] = p.best && p.best->feasible;
  return d;
}

py::object held_out_dict(const std::optional<montecarlo::HeldOutCheck>& h) {
  if (!h) return py::none();
  py::dict d = score_dict(h->score);
  d["success"] = h->score.success_rate();
  d["wilson_low"] = h->wilson.low;
  d["wilson_high"] = h->wilson.high;
  return d;
}

// An optional whole number from Python (None: not given), checked as `smp tune`'s option of
// that name is (apply_tune_overrides checks its range again with the tune's own bounds).
std::optional<long long> whole(const py::object& v, const char* name) {
  if (v.is_none()) return std::nullopt;
  return whole_argument(v, name, std::numeric_limits<long long>::min(),
                        std::numeric_limits<long long>::max());
}

py::dict tune(const py::object& file, const py::object& jobs_arg, const py::object& out_arg,
              const py::object& resume_arg, const py::object& trials, const py::object& evaluations,
              const py::object& held_out, bool figures, const py::object& progress) {
  const std::string path = path_text(file, "file");
  // Every argument is checked before anything runs.
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress: expected a function called with a dict each generation, got " +
                         py::str(py::type::of(progress).attr("__name__")).cast<std::string>());
  const long long jobs_asked = jobs_arg.is_none() ? 0 : whole_argument(jobs_arg, "jobs", 1, 1024);
  const std::string resume = resume_arg.is_none() ? "" : path_text(resume_arg, "resume");
  const std::string out_asked = out_arg.is_none() ? "" : path_text(out_arg, "out");
  montecarlo::TuneLoad loaded = montecarlo::load_tune_file(path);
  raise_if_errors(loaded.diagnostics);
  montecarlo::TuneDefinition& t = *loaded.tune;
  const montecarlo::TuneOverrides overrides{
      whole(trials, "trials"), whole(evaluations, "evaluations"), whole(held_out, "held_out")};
  if (const auto refused = montecarlo::apply_tune_overrides(t, overrides))
    throw py::value_error(*refused);
  // The first training trial, with the skill's own values, is checked before anything is written.
  if (const auto error = montecarlo::first_training_trial_error(t)) raise_error(*error);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const long long jobs = jobs_asked > 0 ? jobs_asked : cores;
  const std::string out = montecarlo::tune_out_folder(t, out_asked, resume);

  volatile std::sig_atomic_t stop = 0;
  montecarlo::TuneRunOptions options;
  options.jobs = static_cast<int>(std::min<long long>(jobs, std::numeric_limits<int>::max()));
  options.out = out;
  options.resume = resume;
  options.resume_command = montecarlo::tune_resume_command(path, out, overrides);
  options.figures = figures;
  options.stop = &stop;
  std::optional<py::error_already_set> progress_failed;  // what `progress` raised: it stopped
  if (!progress.is_none())
    options.on_generation = [&](const montecarlo::TuneProgress& p) {
      py::gil_scoped_acquire gil;  // the only Python the search's thread runs
      if (progress_failed) return;
      try {
        progress(progress_dict(p, t));
      } catch (py::error_already_set& e) {
        progress_failed.emplace(std::move(e));
        stop = SIGINT;  // as Ctrl-C: the running trials finish, the checkpoint is written
      }
    };
  montecarlo::TuneOutcome r;
  run_interruptible([&] { r = montecarlo::run_tune(t, options); }, &stop);
  if (progress_failed) throw std::move(*progress_failed);
  for (const std::string& w : r.warnings)
    if (PyErr_WarnEx(PyExc_RuntimeWarning, w.c_str(), 1) != 0) throw py::error_already_set();
  if (!r.error.empty()) throw py::value_error(r.error);
  if (r.refused) raise_error(*r.refused);
  if (!r.summary.best) throw std::runtime_error("no candidate was evaluated");

  const montecarlo::ResultsTable table = montecarlo::parse_results_csv(
      montecarlo::tune_csv(t, r.evaluations), (std::filesystem::path(out) / "tune.csv").string());
  py::dict columns;  // in tune.csv's column order
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    columns[py::str(table.columns[c])] = tune_column(table, c);
  py::dict best;  // SI, as best.yaml's texts read back
  for (std::size_t j = 0; j < t.search.size(); ++j)
    best[py::str(t.search[j].name)] = r.summary.best_values.si.at(j);
  py::dict result;
  result["summary"] = json_object(montecarlo::tune_summary_json(t, r.evaluations, r.summary));
  result["evaluations"] = columns;
  result["best"] = best;
  result["held_out"] = held_out_dict(r.summary.held_out);
  result["feasible"] = r.feasible && r.held_out_feasible;  // as `smp tune` judges it
  result["training_feasible"] = r.feasible;
  result["out"] = out;
  return result;
}

}  // namespace

void bind_tune(py::module_& m) {
  m.def("tune", &tune, py::arg("file"), py::kw_only(), py::arg("jobs") = py::none(),
        py::arg("out") = py::none(), py::arg("resume") = py::none(), py::arg("trials") = py::none(),
        py::arg("evaluations") = py::none(), py::arg("held_out") = py::none(),
        py::arg("figures") = true, py::arg("progress") = py::none(),
        "Searches a tune file's skill parameters (docs/tuning.md) as `smp tune` does, on `jobs` "
        "threads (default: every core), writing tune.csv, checkpoint.json, best.yaml, "
        "summary.json and (figures) convergence.png into `out` (default: the `resume` folder, "
        "else runs/<tune>-<timestamp>); `resume` a stopped tune's folder; `trials`, "
        "`evaluations`, `held_out` instead of the file's numbers (a bad one raises ValueError). "
        "`progress(dict)` is called once per generation (generation, evaluations, budget, "
        "from_resume, wall_time_s, best: the best score so far or None, feasible); what it "
        "raises stops the tune as Ctrl-C does and is raised. Returns a dict: summary "
        "(summary.json's content), evaluations (tune.csv's columns as 1-D arrays), best "
        "({name: SI value}), held_out (the best's score on the held-out trials, success rate "
        "and its 95 % Wilson interval), feasible, out. Infeasible is no error (feasible False). "
        "The GIL is released while it runs; Ctrl-C lets the running trials finish, writes the "
        "checkpoint and raises KeyboardInterrupt (resume=out goes on).");
}

}  // namespace smp::python
