#pragma once
// What `smp identify` writes: the world file's servo and sensor fields it fitted, as YAML to
// paste over a world's own (fields it does not list keep the world's values), each with its
// 1-sigma uncertainty in a comment; and the servo's as --set overrides.
#include <optional>
#include <string>
#include <vector>

#include "smp/identify/sensor_fit.h"
#include "smp/identify/servo_fit.h"
#include "smp/trace/json.h"

namespace smp::identify {

// `source`: a line saying what was fitted to what (a comment at the top).
std::string identified_sections(const ServoFit& servo, const std::optional<SensorFit>& sensor,
                                const std::string& source);
// "servo.weld_timeconst=10.02 ms", "servo.dead_time=6.01 ms" (or arm.joint_bandwidth=...).
std::vector<std::string> identified_overrides(const ServoFit& servo);
// identify.json: every number of the fit, SI (docs/identify.md): "servo" {field, value,
// value_se, dead_time_s, dead_time_se_s, segments, axes: [{axis, segments, value, value_se,
// dead_time_s, dead_time_se_s, vaf, vaf_pooled}]}, "sensor" (null when not fitted) {samples,
// duration_s, sample_rate_hz, noise_std, noise_se, bias, bias_se (6 numbers each, N and N m)},
// "warnings".
json::Json identified_json(const ServoFit& servo, const std::optional<SensorFit>& sensor);

}  // namespace smp::identify
