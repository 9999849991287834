#include "smp/identify/identification_trace.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace smp::identify {
namespace {

const std::vector<double>& needed(const Trace& trace, const std::string& name) {
  if (!trace.has(name))
    throw std::runtime_error(fmt::format(
        "{}: no column '{}': smp identify reads a trace of `smp run` (docs/trace.md) that has "
        "what the cycle wrote (out_*) and what the robot reported (robot.*)",
        trace.path, name));
  return trace.column(name);
}

std::array<const std::vector<double>*, 6> six(const Trace& trace, const char* prefix,
                                              const std::array<const char*, 6>& names) {
  std::array<const std::vector<double>*, 6> c{};
  for (int i = 0; i < 6; ++i) c[i] = &needed(trace, fmt::format("{}{}", prefix, names[i]));
  return c;
}

}  // namespace

IdentificationTrace identification_trace(const Trace& trace) {
  IdentificationTrace id;
  id.path = trace.path;
  const std::size_t n = trace.rows();
  if (n < 2) throw std::runtime_error(trace.path + ": the trace has fewer than 2 rows");
  const auto out = six(trace, "out_", {"vx", "vy", "vz", "wx", "wy", "wz"});
  const auto twist = six(trace, "robot.", {"vx", "vy", "vz", "wx", "wy", "wz"});
  const auto wrench = six(trace, "robot.", {"fx", "fy", "fz", "tx", "ty", "tz"});
  const std::vector<double>& t = needed(trace, "robot.t");
  const std::vector<double>& stamp = needed(trace, "robot.stamp");
  const std::vector<double>& seq = needed(trace, "robot.seq");
  id.t.resize(n), id.written.resize(n), id.measured.resize(n), id.wrench.resize(n);
  id.stamp.resize(n), id.seq.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t line = k < trace.row_lines.size() ? trace.row_lines[k] : 0;
    for (int i = 0; i < 6; ++i) {
      id.written[k].vector[i] = (*out[i])[k];
      id.measured[k].vector[i] = (*twist[i])[k];
      id.wrench[k].vector[i] = (*wrench[i])[k];
    }
    id.t[k] = t[k], id.stamp[k] = stamp[k];
    if (!id.written[k].vector.allFinite() || !id.measured[k].vector.allFinite() ||
        !id.wrench[k].vector.allFinite() || !std::isfinite(t[k]) || !std::isfinite(stamp[k]) ||
        !(seq[k] >= 0.0))
      throw std::runtime_error(fmt::format(
          "{}:{}: an empty or non-finite out_*, robot.* value: the robot's state is needed at "
          "every row",
          trace.path, line));
    id.seq[k] = static_cast<std::uint64_t>(seq[k]);
    if (k > 0 && !(id.t[k] >= id.t[k - 1]))
      throw std::runtime_error(
          fmt::format("{}:{}: robot.t goes back ({} s after {} s): rows must be successive reads",
                      trace.path, line, id.t[k], id.t[k - 1]));
  }
  std::vector<double> dt;  // a cycle on a repeated controller state is no interval
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (id.t[k + 1] > id.t[k]) dt.push_back(id.t[k + 1] - id.t[k]);
  if (dt.empty()) throw std::runtime_error(trace.path + ": robot.t never changes");
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  id.period = dt[dt.size() / 2];
  for (std::size_t k = 0; k < n; ++k) {
    const std::string& s = trace.states[k];
    if (s.empty()) continue;  // settling
    if (id.visits.empty() || id.visits.back().state != s || id.visits.back().end != k)
      id.visits.push_back({s, k, k});
    id.visits.back().end = k + 1;
  }
  return id;
}

}  // namespace smp::identify
