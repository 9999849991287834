#pragma once
// Recorded sensing for the supervisor's campaign: what the control cycle read from the live
// cell, cycle by cycle, and a robot that serves it again. The skill, the sensing chain and the
// supervisor run for real on a replay; the physics is the recording (commands do not move it).
// A replay can keep the recorded sensor samples, or pass the recorded true wrench through a
// fresh SensorModel (another seed: new noise, quantization and drift over the same physics).
#include <cstdint>
#include <optional>
#include <vector>

#include "smp/robot/robot_io.h"
#include "smp/sim/cell.h"
#include "smp/sim/sensor_model.h"

namespace smp::sim::test {

struct Recording {
  std::vector<RobotState> states;  // what read() gave at cycle k (k advances so far)
  std::vector<Wrench> truth;       // the cell's true wrench behind that sample, N and N m
  std::uint64_t seed = 0;
  double dt = 1e-3;  // s
};

// The live cell, recording every read.
class RecordingRobot final : public SimulatedRobot {
 public:
  RecordingRobot(Cell& cell, Recording& out, std::size_t capacity) : cell_(cell), out_(out) {
    out_.states.reserve(capacity);
    out_.truth.reserve(capacity);
  }
  void read(RobotState& s) noexcept override {
    cell_.read(s);
    const std::size_t k = static_cast<std::size_t>(cycle_);
    if (out_.states.size() == k + 1) {  // a second read in the same cycle
      out_.states[k] = s;
      out_.truth[k] = cell_.true_wrench();
    } else if (out_.states.size() == k && k < out_.states.capacity()) {
      out_.states.push_back(s);
      out_.truth.push_back(cell_.true_wrench());
    }
  }
  void write(const Twist& v) noexcept override { cell_.write(v); }
  void advance(double dt) noexcept override {
    cell_.advance(dt);
    ++cycle_;
  }

 private:
  Cell& cell_;
  Recording& out_;
  std::int64_t cycle_ = 0;
};

// Serves a recording: cycle k reads states[k] (the last one past the end).
class ReplayRobot final : public SimulatedRobot {
 public:
  explicit ReplayRobot(const Recording& r) : r_(r) {}
  // The same physics, sensed again: the recorded true wrench through a new sensor.
  ReplayRobot(const Recording& r, const SensorConfig& sensor, std::uint64_t seed)
      : r_(r), sensor_(std::in_place, sensor, seed) {}

  void read(RobotState& s) noexcept override {
    const std::size_t k = std::min(static_cast<std::size_t>(cycle_), r_.states.size() - 1);
    s = r_.states[k];
    if (sensor_) {
      const double t = static_cast<double>(cycle_) * r_.dt;
      if (sampled_ != cycle_ && sensor_->due(t + r_.dt)) sensor_->sample(r_.truth[k], t, t + r_.dt);
      sampled_ = cycle_;
      s.wrench = sensor_->latest();
    }
  }
  void write(const Twist&) noexcept override {}
  void advance(double) noexcept override { ++cycle_; }
  bool exhausted() const noexcept { return static_cast<std::size_t>(cycle_) >= r_.states.size(); }

 private:
  const Recording& r_;
  std::optional<SensorModel> sensor_;
  std::int64_t cycle_ = 0;
  std::int64_t sampled_ = -1;
};

}  // namespace smp::sim::test
