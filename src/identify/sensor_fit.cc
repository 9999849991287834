#include "smp/identify/sensor_fit.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace smp::identify {

std::optional<SensorFit> fit_sensor(const IdentificationTrace& trace, const CellReplay& truth,
                                    std::string* why, const std::string& still_state,
                                    double settle_time) {
  const auto it = std::find_if(trace.visits.begin(), trace.visits.end(),
                               [&](const StateVisit& v) { return v.state == still_state; });
  if (it == trace.visits.end()) {
    if (why) *why = fmt::format("the trace has no state '{}' (the tool at rest)", still_state);
    return std::nullopt;
  }
  std::vector<std::size_t> rows;  // one per new sample, once the settle time has passed
  for (std::size_t k = it->first; k < it->end; ++k) {
    const bool settled = trace.t[k] - trace.t[it->first] >= settle_time;
    if (settled && (k == 0 || trace.seq[k] != trace.seq[k - 1])) rows.push_back(k);
  }
  const std::size_t n = rows.size();
  if (n < 10) {
    if (why)
      *why = fmt::format(
          "{} new sensor samples in state '{}' after its first {} s: at least 10 "
          "are needed",
          n, still_state, settle_time);
    return std::nullopt;
  }
  SensorFit f;
  f.samples = n;
  f.duration = trace.t[rows.back()] - trace.t[rows.front()];
  std::vector<double> dt;
  for (std::size_t i = 1; i < n; ++i) dt.push_back(trace.stamp[rows[i]] - trace.stamp[rows[i - 1]]);
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  f.sample_rate = dt[dt.size() / 2] > 0.0 ? 1.0 / dt[dt.size() / 2] : 0.0;

  // Per channel: the least-squares line in time, the residuals' deviation; the mean less truth.
  double t_mean = 0.0;
  for (std::size_t r : rows) t_mean += trace.stamp[r];
  t_mean /= static_cast<double>(n);
  double stt = 0.0;
  for (std::size_t r : rows) stt += (trace.stamp[r] - t_mean) * (trace.stamp[r] - t_mean);
  for (int c = 0; c < 6; ++c) {
    double mean = 0.0, true_mean = 0.0;
    for (std::size_t r : rows)
      mean += trace.wrench[r].vector[c], true_mean += truth.true_wrench[r].vector[c];
    mean /= static_cast<double>(n), true_mean /= static_cast<double>(n);
    double sty = 0.0;
    for (std::size_t r : rows)
      sty += (trace.stamp[r] - t_mean) * (trace.wrench[r].vector[c] - mean);
    const double slope = stt > 0.0 ? sty / stt : 0.0;
    double ss = 0.0;
    for (std::size_t r : rows) {
      const double e = trace.wrench[r].vector[c] - mean - slope * (trace.stamp[r] - t_mean);
      ss += e * e;
    }
    const double sigma = std::sqrt(ss / static_cast<double>(n - 2));
    f.noise_std[c] = sigma;
    f.noise_se[c] = sigma / std::sqrt(2.0 * static_cast<double>(n - 2));
    f.bias[c] = mean - true_mean;
    f.bias_se[c] = sigma / std::sqrt(static_cast<double>(n));
  }
  return f;
}

}  // namespace smp::identify
