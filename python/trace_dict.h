#pragma once
// A trace (trace/trace_reader.h) as {column name: 1-D NumPy array}, in its column order:
// float64 for numbers (NaN for an empty cell), str for the text columns.
#include "bindings.h"
#include "smp/trace/trace_reader.h"

namespace smp::python {

py::dict trace_dict(const Trace& trace);

}  // namespace smp::python
