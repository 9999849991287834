#pragma once
// The project's version, CMake's PROJECT_VERSION (e.g. "0.1.0").
#include <string_view>

namespace smp {

std::string_view version() noexcept;

}  // namespace smp
