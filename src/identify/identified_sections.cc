#include "smp/identify/identified_sections.h"

#include <fmt/format.h>

namespace smp::identify {
namespace {

// A servo field's value in its printed unit, 4 significant digits (an uncertainty: 2).
std::string servo_value(const ServoParameter& p, double si) {
  return fmt::format("{:.4g} {}", si / p.unit_scale, p.unit);
}
std::string servo_se(const ServoParameter& p, double si) {
  return fmt::format("{:.2g} {}", si / p.unit_scale, p.unit);
}

std::string field_name(const ServoParameter& p) {
  return p.field.substr(p.field.find('.') + 1);  // "weld_timeconst"
}

// {force: [a N, b N, c N], torque: [d N m, e N m, f N m]}
std::string wrench_text(const Vec6& v) {
  return fmt::format(
      "{{force: [{:.4g} N, {:.4g} N, {:.4g} N], torque: [{:.4g} N m, {:.4g} N m, "
      "{:.4g} N m]}}",
      v[0], v[1], v[2], v[3], v[4], v[5]);
}

std::string wrench_comment(const Vec6& se) {
  return fmt::format("+- [{:.2g}, {:.2g}, {:.2g}] N, [{:.2g}, {:.2g}, {:.2g}] N m", se[0], se[1],
                     se[2], se[3], se[4], se[5]);
}

}  // namespace

std::string identified_sections(const ServoFit& servo, const std::optional<SensorFit>& sensor,
                                const std::string& source) {
  const ServoParameter& p = servo.parameter;
  std::string y = fmt::format(
      "# {}\n# Paste over the world file's own fields (those not listed keep the world's). "
      "Uncertainties are 1 sigma:\n# the servo's over {} segments of the excited axes, the "
      "sensor's for white noise (docs/identify.md).\n",
      source, servo.pooled_segments);
  const std::string section = p.field.substr(0, p.field.find('.'));
  const std::string value = servo_value(p, servo.value);
  const std::string dead = fmt::format("{:.4g} ms", servo.dead_time * 1e3);
  if (section == "servo") {
    y += fmt::format("servo:\n  {}: {}  # +- {}\n  dead_time: {}  # +- {:.2g} ms\n", field_name(p),
                     value, servo_se(p, servo.value_se), dead, servo.dead_time_se * 1e3);
  } else {
    y += fmt::format("{}:\n  {}: {}  # +- {}\nservo:\n  dead_time: {}  # +- {:.2g} ms\n", section,
                     field_name(p), value, servo_se(p, servo.value_se), dead,
                     servo.dead_time_se * 1e3);
  }
  if (sensor) {
    y += fmt::format(
        "sensor:  # {} samples at rest over {:.3g} s\n  sample_rate: {:.4g} Hz\n  noise_std: {}  "
        "# {}\n  bias: {}  # {}\n",
        sensor->samples, sensor->duration, sensor->sample_rate, wrench_text(sensor->noise_std),
        wrench_comment(sensor->noise_se), wrench_text(sensor->bias),
        wrench_comment(sensor->bias_se));
  }
  return y;
}

json::Json identified_json(const ServoFit& servo, const std::optional<SensorFit>& sensor) {
  using json::Json, json::number;
  const auto six = [](const Vec6& v) {
    Json a = Json::array();
    for (int i = 0; i < 6; ++i) a.push_back(number(v[i]));
    return a;
  };
  Json axes = Json::array();
  for (int i = 0; i < 6; ++i) {
    const AxisFit& a = servo.axes[i];
    const bool fitted = a.segments >= 2;
    axes.push_back({{"axis", kAxisNames[i]},
                    {"segments", a.segments},
                    {"value", fitted ? number(a.value) : Json()},
                    {"value_se", fitted ? number(a.value_se) : Json()},
                    {"dead_time_s", fitted ? number(a.dead_time) : Json()},
                    {"dead_time_se_s", fitted ? number(a.dead_time_se) : Json()},
                    {"vaf", fitted ? number(a.vaf) : Json()},
                    {"vaf_pooled", fitted ? number(a.vaf_pooled) : Json()}});
  }
  Json j;
  j["servo"] = {{"field", servo.parameter.field},
                {"value", number(servo.value)},
                {"value_se", number(servo.value_se)},
                {"dead_time_s", number(servo.dead_time)},
                {"dead_time_se_s", number(servo.dead_time_se)},
                {"segments", servo.pooled_segments},
                {"axes", axes}};
  j["sensor"] = sensor ? Json({{"samples", sensor->samples},
                               {"duration_s", number(sensor->duration)},
                               {"sample_rate_hz", number(sensor->sample_rate)},
                               {"noise_std", six(sensor->noise_std)},
                               {"noise_se", six(sensor->noise_se)},
                               {"bias", six(sensor->bias)},
                               {"bias_se", six(sensor->bias_se)}})
                       : Json();
  j["warnings"] = servo.warnings;
  return j;
}

std::vector<std::string> identified_overrides(const ServoFit& servo) {
  return {fmt::format("{}={}", servo.parameter.field, servo_value(servo.parameter, servo.value)),
          fmt::format("servo.dead_time={:.4g} ms", servo.dead_time * 1e3)};
}

}  // namespace smp::identify
