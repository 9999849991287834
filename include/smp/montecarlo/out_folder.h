#pragma once
// The output folder a run, a sweep or a tune writes to when none is named. Setup-time code.
#include <string>

namespace smp::montecarlo {

// runs/<name>-<timestamp>, or runs/<timestamp> for an empty name (local time, %Y%m%d-%H%M%S),
// relative to the working directory.
std::string default_out_folder(const std::string& name = "");

}  // namespace smp::montecarlo
