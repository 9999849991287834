#pragma once
// The two JSON atoms the reports write (summary.json of a run and of a sweep).
#include <string>

namespace smp::json {

std::string string(const std::string& s);  // "\"text\"", escaped
std::string number(double v);              // 9 significant digits; null when not finite

}  // namespace smp::json
