// The controller's latency (servo.dead_time): a written reference reaches the servo exactly
// dead_time later, and a cell with it moves as the cell without it, dead_time later.
#include "smp/sim/command_delay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "cell_support.h"

namespace smp::sim {
namespace {

Twist along_x(double v) { return Twist(Vec3(v, 0, 0), Vec3::Zero()); }

TEST(CommandDelay, AReferenceIsDueExactlyTheDelayAfterItsWrite) {
  constexpr double kStep = 0.25e-3, kDelay = 3e-3;  // s
  CommandDelay delay(kDelay, kStep);
  // Written every millisecond (k mm/s at k ms), read at every physics step: due at t is the
  // write of floor((t - 3 ms) / 1 ms), zero before the first is due.
  for (int step = 0; step < 200; ++step) {
    const double t = step * kStep;
    if (step % 4 == 0) delay.push(t, along_x(1e-3 * (step / 4)));
    const int due_write = static_cast<int>(std::floor((t - kDelay) / 1e-3 + 1e-9));
    const double expected = due_write < 0 ? 0.0 : 1e-3 * due_write;
    ASSERT_EQ(delay.due(t).linear().x(), expected) << "t = " << t;
  }
}

TEST(CommandDelay, WithoutDelayAWriteIsDueAtOnceAndALaterWriteOfTheSameInstantReplacesIt) {
  CommandDelay delay(0.0, 1e-3);
  delay.push(0.0, along_x(1.0));
  delay.push(0.0, along_x(2.0));  // the same instant: the program changed its mind
  EXPECT_EQ(delay.due(0.0).linear().x(), 2.0);
  delay.push(1e-3, along_x(3.0));
  EXPECT_EQ(delay.due(0.5e-3).linear().x(), 2.0);
  EXPECT_EQ(delay.due(1e-3).linear().x(), 3.0);
}

TEST(CommandDelay, WritesFasterThanTheStepsLoseNothingThatIsDue) {
  // A ring of ceil(1 ms / 1 ms) + 2 = 3 writes, given 5 before reading: the oldest come due
  // on the way, and the last written before t - delay is still what is due.
  CommandDelay delay(1e-3, 1e-3);
  for (int k = 0; k < 5; ++k) delay.push(k * 1e-3, along_x(k));
  EXPECT_EQ(delay.due(4e-3).linear().x(), 3.0);
  EXPECT_EQ(delay.due(5e-3).linear().x(), 4.0);
}

TEST(CommandDelay, RefusesANegativeOrNonFiniteDelay) {
  EXPECT_THROW(CommandDelay(-1e-3, 1e-3), std::invalid_argument);
  EXPECT_THROW(CommandDelay(NAN, 1e-3), std::invalid_argument);
  EXPECT_THROW(CommandDelay(1e-3, 0.0), std::invalid_argument);
}

// The tool's measured twist in free space under a step of the reference at 400 ms (once the
// start's transient has settled), 1 kHz cycles.
std::vector<Twist> step_response(double dead_time) {
  WorldConfig c;
  c.start.position = Vec3(0, 0, 0.03);  // m, 30 mm above the mating face: free space
  c.servo.dead_time = dead_time;
  Cell cell(c);
  std::vector<Twist> twists;
  int k = 0;
  test::run(cell, 0.5, [&](const RobotState& s, bool&) {
    twists.push_back(s.twist);
    return k++ >= 400 ? Twist(Vec3(0.01, 0, -0.005), Vec3(0, 0, 0.1)) : Twist::Zero();
  });
  return twists;
}

TEST(CellDeadTime, TheCellWithALatencyMovesAsTheCellWithoutItThatMuchLater) {
  const std::vector<Twist> prompt = step_response(0.0);
  const std::vector<Twist> late = step_response(0.004);  // 4 cycles
  ASSERT_EQ(prompt.size(), late.size());
  double moved = 0.0;
  for (std::size_t k = 0; k <= 400; ++k) ASSERT_EQ(late[k].vector, prompt[k].vector) << k;
  for (std::size_t k = 401; k <= 404; ++k) ASSERT_EQ(late[k].vector, late[400].vector) << k;
  for (std::size_t k = 300; k < 400; ++k) ASSERT_LT(prompt[k].vector.norm(), 1e-6) << k;  // still
  for (std::size_t k = 404; k < late.size(); ++k) {
    ASSERT_LT((late[k].vector - prompt[k - 4].vector).norm(), 1e-6) << k;
    moved = std::max(moved, late[k].linear().x());
  }
  EXPECT_GT(moved, 0.009);  // m/s: the step was followed
}

}  // namespace
}  // namespace smp::sim
