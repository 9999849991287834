// Fuzzes the trace reader (what `smp plot` and `smp replay` read): any input must either parse
// or be refused with a std::runtime_error; it must never crash, hang or grow without bound.
// A trace that parses is also handed to the replay's reader of the recorded sensing.
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "smp/trace/replay.h"
#include "smp/trace/trace_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const smp::TraceRows rows : {smp::TraceRows::kSkill, smp::TraceRows::kAll}) {
    try {
      const smp::Trace trace = smp::parse_trace(text, "fuzz.csv", rows);
      for (const auto& column : trace.values) {
        if (column.size() != trace.rows()) __builtin_trap();  // a ragged trace
      }
      if (trace.row_lines.size() != trace.rows()) __builtin_trap();
      if (rows == smp::TraceRows::kAll) (void)smp::recorded_sensing(trace);
    } catch (const std::runtime_error&) {
      // refused with a message: fine
    }
  }
  return 0;
}
