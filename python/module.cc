// The Python module `smp` (docs/python.md): the skill loader, the primitive catalog, runs in
// the simulated cell, sweeps, tunes and traces, through the library the CLI uses.
#include "bindings.h"
#include <string>

#include "smp/version.h"

namespace {

namespace py = pybind11;

// The interpreter the module was built for (CMake's Python_EXECUTABLE) and its version.
constexpr const char* kBuiltFor = SMP_PYTHON_EXECUTABLE;
constexpr const char* kBuiltForVersion = SMP_PYTHON_VERSION;

// Raises ImportError when this interpreter cannot import numpy (the arrays smp returns), naming
// both interpreters: a python3 first on PATH other than the one the module was built for (a
// pyenv or conda one) would otherwise import smp and fail at the first smp.run.
void require_numpy() {
  try {
    py::module_::import("numpy");
  } catch (py::error_already_set& e) {
    const py::module_ sys = py::module_::import("sys");
    const std::string here = py::str(sys.attr("executable"));
    const std::string full = py::str(sys.attr("version"));
    const std::string version = full.substr(0, full.find(' '));  // "3.11.2"
    throw py::import_error(
        "smp needs numpy, which this Python (" + here + ", " + version +
        ") cannot import (" + std::string(py::str(e.value())) + "); smp was built for " +
        kBuiltFor + " (Python " + kBuiltForVersion + "): run that interpreter, or install numpy " +
        "for this one (docs/python.md)");
  }
}

}  // namespace

PYBIND11_MODULE(smp, m) {
  namespace python = smp::python;
  require_numpy();
  m.attr("built_for") = std::string(kBuiltFor);  // the interpreter the module was built for
  m.doc() =
      "smp: sensorimotor primitives for force-sensing robot assembly (docs/python.md). "
      "load_skill, describe, primitives, run, read_trace, sweep, tune.";
  m.attr("__version__") = std::string(smp::version());
  python::bind_errors(m);
  python::bind_skill(m);
  python::bind_describe(m);
  python::bind_trace(m);
  python::bind_run(m);
  python::bind_sweep(m);
  python::bind_tune(m);
}
