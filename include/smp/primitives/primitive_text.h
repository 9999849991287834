#pragma once
// A primitive type described in words, as `smp describe` prints it and the Python module's
// smp.describe gives it: each parameter's valid range, default and unit, the events, the
// output, and the whole description as text or as Markdown (docs/primitives.md). Setup only.
#include <string>

#include "smp/config/params.h"
#include "smp/primitives/event.h"
#include "smp/primitives/primitive.h"

namespace smp {

std::string param_default_text(const ParamInfo& p);  // "required", or the default's value
std::string param_range_text(const ParamInfo& p);    // "0.001 to 10 m/s", "one of a, b", ...
std::string param_unit_text(const ParamInfo& p);     // the SI unit a bare number is in
std::string events_text(const EventSet& events);     // "contact, lost (fault)", or "none"
std::string output_text(const PrimitiveInfo& info);  // "sensing", "action, summed into v_cmd"

// What `smp describe TYPE` prints for one type (ending in an empty line), and its section of
// `smp describe --markdown`.
std::string primitive_text(const PrimitiveInfo& info);
std::string primitive_markdown(const PrimitiveInfo& info);

}  // namespace smp
