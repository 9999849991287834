#pragma once
// The ground-truth columns of a run's trace, from Cell::truth() after every cycle: truth.depth
// (m), truth.seated (0/1), truth.x, truth.y, truth.z (m, the plug's tip in the receptacle's
// frame), truth.yaw and truth.tilt (rad), truth.qw, truth.qx, truth.qy, truth.qz (the plug's
// tip frame's orientation in the receptacle's frame: what `smp render` draws the part by).
// update() runs on the cycle's thread: it allocates nothing.
#include <string>
#include <utility>
#include <vector>

#include "smp/sim/cell.h"

namespace smp::sim {

class TruthColumns {
 public:
  TruthColumns() = default;
  TruthColumns(const TruthColumns&) = delete;  // columns() points into it
  TruthColumns& operator=(const TruthColumns&) = delete;

  void update(const Cell& cell) noexcept;
  // Names and values for a TraceRecorder's extra columns; valid while this lives.
  std::vector<std::pair<std::string, const double*>> columns() const;

 private:
  double depth_ = 0.0, seated_ = 0.0;  // m, 0/1
  Vec3 tip_ = Vec3::Zero();            // m
  double yaw_ = 0.0, tilt_ = 0.0;      // rad
  Eigen::Vector4d q_{0.0, 0.0, 0.0, 1.0};  // receptacle_R_part as x, y, z, w
};

}  // namespace smp::sim
