#pragma once
// What `smp identify` writes: the world file's servo and sensor fields it fitted, as YAML to
// paste over a world's own (fields it does not list keep the world's values), each with its
// 1-sigma uncertainty in a comment; and the servo's as --set overrides.
#include <optional>
#include <string>
#include <vector>

#include "smp/identify/sensor_fit.h"
#include "smp/identify/servo_fit.h"

namespace smp::identify {

// `source`: a line saying what was fitted to what (a comment at the top).
std::string identified_sections(const ServoFit& servo, const std::optional<SensorFit>& sensor,
                                const std::string& source);
// "servo.weld_timeconst=10.02 ms", "servo.dead_time=6.01 ms" (or arm.joint_bandwidth=...).
std::vector<std::string> identified_overrides(const ServoFit& servo);

}  // namespace smp::identify
