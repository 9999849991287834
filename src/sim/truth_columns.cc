#include "smp/sim/truth_columns.h"

namespace smp::sim {

void TruthColumns::update(const Cell& cell) noexcept {
  const CellTruth t = cell.truth();
  depth_ = t.depth;
  seated_ = t.seated ? 1.0 : 0.0;
  tip_ = t.tip;
  yaw_ = t.yaw;
  tilt_ = t.tilt;
  q_ = t.orientation.coeffs();  // x, y, z, w
}

std::vector<std::pair<std::string, const double*>> TruthColumns::columns() const {
  return {{"truth.depth", &depth_}, {"truth.seated", &seated_}, {"truth.x", &tip_.x()},
          {"truth.y", &tip_.y()},   {"truth.z", &tip_.z()},     {"truth.yaw", &yaw_},
          {"truth.tilt", &tilt_},   {"truth.qw", &q_.w()},      {"truth.qx", &q_.x()},
          {"truth.qy", &q_.y()},    {"truth.qz", &q_.z()}};
}

}  // namespace smp::sim
