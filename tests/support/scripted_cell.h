#pragma once
// A scripted D-connector cell for tests that need no physics engine: the tool follows v_ref
// exactly (task frame, tool upright) and contact forces are springs on the position. The
// receptacle's near long wall is the plane y = 0 up to its top at z = 0; its opening spans y in
// [2, 14] mm, where the plug can go down to a floor at z = -5 mm and is held in x within
// +-0.2 mm of where it entered.
#include <atomic>
#include <cmath>

#include "smp/robot/robot_io.h"

namespace smp::test {

struct ScriptedCell {
  static constexpr double k = 5e4;  // N/m, every contact spring
  Vec3 p{0, -3e-3, -2e-3};          // m, task frame: beside the wall, tip below its top
  bool inside = false;
  double x_entry = 0;

  Wrench force() const {
    Vec3 f = Vec3::Zero();
    const bool over_opening = p.y() > 2e-3 && p.y() < 14e-3;
    if (!inside && p.z() < 0 && p.y() > 0 && !over_opening) f.y() = -k * p.y();
    if (inside) {
      const double dx = p.x() - x_entry;
      if (std::abs(dx) > 2e-4) f.x() = -k * (dx - std::copysign(2e-4, dx));
      if (p.z() < -5e-3) f.z() = k * (-5e-3 - p.z());
    }
    return Wrench(f, Vec3::Zero());
  }
  void move(const Twist& v_ref, double dt) {
    p += Vec3(v_ref.linear()) * dt;
    if (!inside && p.z() < 0 && p.y() > 2e-3 && p.y() < 14e-3) inside = true, x_entry = p.x();
  }
};

// The scripted cell behind the robot interface, with a constant sensor bias. Halted (any
// thread), it holds still: the command is zero from the next advance on.
class ScriptedRobot final : public SimulatedRobot, public Haltable {
 public:
  explicit ScriptedRobot(const Wrench& bias = Wrench()) : bias_(bias) {}
  void read(RobotState& s) noexcept override {
    s.t = t_;
    s.task_T_tool = Pose(cell.p, Quat::Identity());
    s.twist = v_;
    s.wrench.wrench = cell.force() + bias_;
    s.wrench.stamp = t_;
    s.wrench.seq = seq_++;
  }
  void write(const Twist& v) noexcept override { v_ = halted() ? Twist::Zero() : v; }
  void advance(double dt) noexcept override {
    if (halted()) v_ = Twist::Zero();
    cell.move(v_, dt);
    t_ += dt;
  }
  void halt() noexcept override { halted_.store(true, std::memory_order_relaxed); }
  bool halted() const noexcept { return halted_.load(std::memory_order_relaxed); }
  ScriptedCell cell;

 private:
  std::atomic<bool> halted_{false};
  Wrench bias_;
  Twist v_;
  double t_ = 0.0;
  std::uint64_t seq_ = 0;
};

}  // namespace smp::test
