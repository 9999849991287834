#pragma once
// What `smp identify` reads of a run's trace (docs/trace.md, docs/identify.md): per row, the
// robot's clock, the twist the cycle wrote to the robot (out_*) and the twist and raw wrench the
// robot reported (robot.*), and the skill's state visits. Rows of the settling cycles are kept:
// a replay writes what the run wrote, from the first row on.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "smp/spatial/twist.h"
#include "smp/spatial/wrench.h"
#include "smp/trace/trace_reader.h"

namespace smp::identify {

// The axes of a twist, in Twist::vector's order (tool frame).
inline constexpr const char* kAxisNames[6] = {"x", "y", "z", "rx", "ry", "rz"};

// Rows [first, end) of the trace spent in one state, entered at `first`.
struct StateVisit {
  std::string state;
  std::size_t first = 0;
  std::size_t end = 0;
};

struct IdentificationTrace {
  std::string path;                // for messages
  std::vector<double> t;           // s, robot.t: the robot's clock at each row's read
  std::vector<Twist> written;      // out_*: what the cycle wrote (m/s, rad/s, tool frame)
  std::vector<Twist> measured;     // robot.v*, robot.w*: the twist the robot reported
  std::vector<Wrench> wrench;      // robot.f*, robot.t*: the raw sample held at that read
  std::vector<double> stamp;       // s, robot.stamp: when the sensor took that sample
  std::vector<std::uint64_t> seq;  // robot.seq: the sensor's sample counter
  std::vector<StateVisit> visits;  // the skill's states in the order visited (no settling rows)
  double period = 0.0;             // s, the median interval of robot.t's changes: the period

  std::size_t rows() const noexcept { return t.size(); }
};

// From a trace read with TraceRows::kAll. @throw std::runtime_error naming the trace: a column
// it lacks (out_*, robot.t, robot.v*, robot.w*, robot.f*, robot.t*, robot.stamp, robot.seq),
// fewer than 2 rows, a non-finite value, or robot.t going back or never changing. (A row whose
// robot.t repeats the row before is a cycle on a repeated controller state: a robot's trace has
// a few.)
IdentificationTrace identification_trace(const Trace& trace);

}  // namespace smp::identify
