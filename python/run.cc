// smp.run: one run of a skill in the simulated cell, as `smp run` makes it, its trace kept in
// memory by the recorder instead of written.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "bindings.h"
#include "smp/sim/cell_run.h"
#include "smp/sim/run_files.h"
#include "smp/sim/run_columns.h"
#include "smp/trace/summary.h"
#include "smp/trace/trace_recorder.h"
#include "trace_dict.h"

namespace smp::python {
namespace {

py::tuple run(const py::object& skill, const py::object& world, const py::object& seed,
              const py::object& overrides, double max_time, bool settling) {
  std::string skill_path;
  std::vector<std::string> sets;
  if (py::hasattr(skill, "path") && py::hasattr(skill, "overrides")) {  // an smp.Skill
    skill_path = skill.attr("path").cast<std::string>();
    sets = skill.attr("overrides").cast<std::vector<std::string>>();
  } else {
    skill_path = path_text(skill, "skill");
  }
  for (std::string& s : set_texts(overrides)) sets.push_back(std::move(s));
  if (!std::isfinite(max_time) || max_time <= 0)
    throw py::value_error("max_time: " + py::repr(py::float_(max_time)).cast<std::string>() +
                          " is not a time in seconds above 0");
  // As `smp run --seed`: a whole number from 0 to 2^63 - 1.
  const std::int64_t seed_value =
      seed.is_none() ? -1
                     : whole_argument(seed, "seed", 0, std::numeric_limits<std::int64_t>::max());

  sim::RunFiles files =
      sim::load_run_files(skill_path, world.is_none() ? "" : path_text(world, "world"),
                          skill::split_overrides(parse_set_texts(sets)));
  raise_if_errors(files.skill.diagnostics);
  raise_if_errors(files.world->diagnostics);
  sim::WorldConfig& config = *files.world->world;
  if (seed_value >= 0) config.seed = static_cast<std::uint64_t>(seed_value);
  sim::CellRun cell_run(std::move(*files.skill.skill),
                        config);  // std::invalid_argument: ValueError
  sim::RunColumns run_columns(config);  // the columns `smp run` records: truth, the arm's
  TraceRecorder::Options options;
  options.memory_rows = settling ? TraceRows::kAll : TraceRows::kSkill;
  TraceRecorder trace(cell_run.skill(), run_columns.columns(), std::move(options));
  volatile std::sig_atomic_t stop = 0;
  RunSummary summary;
  run_interruptible(
      [&] {
        summary = cell_run.run(
            max_time,
            [&](const ControlCycle& c, const sim::Cell& cell) {
              run_columns.update(c, cell);
              trace.record(c);
            },
            &stop);
        trace.stop();  // every record kept
      },
      &stop);
  summary.trace = RunSummary::TraceStats{trace.records(), trace.dropped()};
  if (trace.dropped() > 0) {
    const std::string lost = "the trace lost " + std::to_string(trace.dropped()) + " of " +
                             std::to_string(trace.records()) + " records (its ring was full)";
    if (PyErr_WarnEx(PyExc_RuntimeWarning, lost.c_str(), 1) != 0) throw py::error_already_set();
  }
  return py::make_tuple(json_object(to_json(summary)), trace_dict(trace.take_trace()));
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("skill"), py::kw_only(), py::arg("world") = py::none(),
        py::arg("seed") = py::none(), py::arg("overrides") = py::none(), py::arg("max_time") = 60.0,
        py::arg("settling") = false,
        "Runs a skill (a path or an smp.Skill) in the simulated cell in lockstep, as `smp run` "
        "does: world (default: the skill's worlds/<name>.yaml), seed (default: the world "
        "file's), overrides {name: value} (skill parameters, dotted world fields), max_time "
        "(s, simulated). Returns (summary, trace): summary.json's content as a dict, and the "
        "trace's columns as {name: 1-D array} (the skill's rows, every row with "
        "settling=True), taken from the recorder in memory. The GIL is released while it runs; "
        "Ctrl-C stops it with KeyboardInterrupt.");
}

}  // namespace smp::python
