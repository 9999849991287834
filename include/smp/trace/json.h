#pragma once
// JSON for the reports (summary.json of a run and of a sweep), through nlohmann-json: objects
// keep their fields in the order written, and every double reads back as the same double.
#include <nlohmann/json.hpp>
#include <string>

namespace smp::json {

using Json = nlohmann::ordered_json;

Json number(double v);            // null when not finite
std::string text(const Json& j);  // indented by 2, ending in a newline; bad UTF-8 replaced

}  // namespace smp::json
