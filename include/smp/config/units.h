#pragma once
// Quantities as a person writes them in a skill file: "5 mm/s", "2 deg", "0.7 Hz", "4 N",
// converted to SI. A bare number is already SI. A unit of the wrong kind is an error.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "smp/config/quantity.h"

namespace smp {

struct QuantityParse {
  double value = 0.0;   // SI
  std::string error;    // empty on success: "expected a velocity (e.g. '5 mm/s'), got a force ('4 N')"
};

// Parses "NUMBER" or "NUMBER UNIT" as the expected quantity.
QuantityParse parse_quantity(std::string_view text, Quantity expected);
// The units accepted for a quantity, as written: {"m/s", "mm/s", ...}; the SI one first.
std::vector<std::string> units_of(Quantity q);
// "'5 mm/s'": an example for error messages.
std::string example_of(Quantity q);
// "a velocity", "an angle".
std::string a_quantity(Quantity q);

}  // namespace smp
