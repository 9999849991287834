// A trace as NumPy arrays by column: read from a trace.csv (smp.read_trace), or kept in memory
// by a run's recorder (smp.run).
#include "bindings.h"
#include "smp/trace/trace_reader.h"
#include "trace_dict.h"

namespace smp::python {

py::dict trace_dict(const Trace& trace) {
  py::dict columns;  // in the trace's column order
  for (std::size_t i = 0; i < trace.columns.size(); ++i) {
    columns[py::str(trace.columns[i])] = is_text_column(trace.columns[i])
                                             ? text_array(trace.text[i])
                                             : number_array(trace.values[i]);
  }
  return columns;
}

void bind_trace(py::module_& m) {
  m.def(
      "read_trace",
      [](const py::object& path, bool settling) {
        const std::string file = path_text(path);
        Trace trace;
        {
          py::gil_scoped_release release;
          trace = read_trace(file, settling ? TraceRows::kAll : TraceRows::kSkill);
        }
        return trace_dict(trace);
      },
      py::arg("path"), py::arg("settling") = false,
      "A trace.csv's columns (docs/trace.md) as {name: 1-D array}: float64 for numbers (NaN "
      "for an empty cell), str for state, phase, events and supervisor. The skill's rows, or "
      "every row with settling=True. Raises RuntimeError 'FILE:LINE: message' for a malformed "
      "trace.");
}

}  // namespace smp::python
