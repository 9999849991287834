#include "smp/trace/json.h"

#include <cmath>

namespace smp::json {

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(); }

std::string text(const Json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace smp::json
