// The Python module `smp` (docs/python.md): the skill loader, the primitive catalog, runs in
// the simulated cell, sweeps, tunes and traces, through the library the CLI uses.
#include "bindings.h"
#include "smp/version.h"

PYBIND11_MODULE(smp, m) {
  namespace python = smp::python;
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
