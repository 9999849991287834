#pragma once
// What the Python module's files share (docs/python.md): each topic's bind_* function, the
// conversions from the library's results to Python objects, and the wait that lets Ctrl-C stop
// a run, a sweep or a tune. No logic of its own: everything goes through the library the CLI uses.
#include <pybind11/pybind11.h>

#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "smp/diagnostics/diagnostics.h"
#include "smp/skill/loader.h"

namespace smp::python {

namespace py = pybind11;

void bind_errors(py::module_& m);    // smp.SkillError, smp.SkillWarning
void bind_skill(py::module_& m);     // smp.Skill, smp.load_skill
void bind_describe(py::module_& m);  // smp.describe, smp.primitives
void bind_trace(py::module_& m);     // smp.read_trace
void bind_run(py::module_& m);       // smp.run
void bind_sweep(py::module_& m);     // smp.sweep
void bind_tune(py::module_& m);      // smp.tune

// Raises smp.SkillError for the first error of `d` (file, line, column, message as attributes;
// str() every message, one a line, as the CLI prints them) when it has one; else issues each of
// its warnings as an smp.SkillWarning. @throw py::error_already_set
void raise_if_errors(const Diagnostics& d);
[[noreturn]] void raise_error(const Diagnostic& error);

// {"name": value} as the CLI's --set name=value texts: a bool as true/false, a number as the
// shortest text that reads back to it, a str as it is, a sequence as [a, b, c].
std::vector<std::string> set_texts(const py::handle& overrides);
std::vector<skill::Override> parse_set_texts(
    const std::vector<std::string>& sets);  // @throw ValueError

// A path from a str or an os.PathLike (bytes too, as os.fspath takes them).
// @throw TypeError "NAME: expected a path (str or os.PathLike), got int", ValueError "NAME: the
// path has a NUL character" (the operating system would read it cut there).
std::string path_text(const py::handle& path, const char* name = "path");

// A whole number argument: a Python int (or a NumPy integer), not a bool, str or float, in
// [low, high], checked as Python's own integer before any cast (2**63 is refused, not wrapped).
// @throw TypeError "NAME: expected a whole number, got str '7'", ValueError "NAME: 2**63 ... is
// not a whole number from LOW to HIGH".
long long whole_argument(const py::handle& value, const char* name, long long low, long long high);

// `shard` as (K, N): a tuple or list of two whole numbers. @throw TypeError naming it.
std::pair<long long, long long> shard_argument(const py::handle& value);

// JSON text (summary.json's) as Python objects, through Python's json module.
py::object json_object(const std::string& text);

// A column as a 1-D NumPy array: float64 numbers, or str for text.
py::object number_array(const std::vector<double>& values);
py::object text_array(const std::vector<std::string>& values);

// Runs `work` on another thread with the GIL released, checking Python's signals every 20 ms
// from this one: on Ctrl-C, *stop is set to SIGINT, the work is waited for and KeyboardInterrupt
// raised. What `work` throws is thrown here.
void run_interruptible(const std::function<void()>& work, volatile std::sig_atomic_t* stop);

}  // namespace smp::python
