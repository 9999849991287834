#include "smp/sim/arm_columns.h"

#include <fmt/format.h>

namespace smp::sim {

void ArmColumns::update(const RobotState& state) noexcept {
  q_ = state.joints.q;
  manipulability_ = state.joints.manipulability;
  damping_ = state.joints.damping;
}

std::vector<std::pair<std::string, const double*>> ArmColumns::columns() const {
  std::vector<std::pair<std::string, const double*>> out;
  for (std::size_t i = 0; i < q_.size(); ++i)
    out.emplace_back(fmt::format("arm.q{}", i + 1), &q_[i]);
  out.emplace_back("arm.manipulability", &manipulability_);
  out.emplace_back("arm.damping", &damping_);
  return out;
}

}  // namespace smp::sim
