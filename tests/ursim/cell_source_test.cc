// The emulated arm keeps moving through the periods a late controller cycle skips (issue 34): a
// real arm's physics does not wait for its controller's computer, so a cycle that comes k
// periods late advances the cell by k + 1 periods, not one (up to the catch-up cap).
#include "smp/ursim/cell_source.h"

#include <gtest/gtest.h>

#include "smp/sim/world_file.h"
#include "smp/ursim/controller.h"

namespace smp::ursim {
namespace {

constexpr double kDt = kControllerPeriod;  // s

class CellSourceTime : public ::testing::Test {
 protected:
  CellSourceTime()
      : source_(*sim::load_world_file(SMP_SOURCE_DIR "/worlds/dconnector_9pin_ur5e.yaml").world) {}

  double sample_at(double t) {  // s of physics after the cycle at controller time t
    source_.sample(t, inputs_, state_);
    return source_.physics_time();
  }

  CellSource source_;
  ControllerInputs inputs_;
  ControllerState state_;
};

TEST_F(CellSourceTime, EachCycleOnTimeAdvancesOnePeriod) {
  const double t0 = 100.0;
  const double first = sample_at(t0);
  for (int k = 1; k <= 5; ++k) EXPECT_NEAR(sample_at(t0 + k * kDt), first + k * kDt, 1e-9);
}

TEST_F(CellSourceTime, ALateCycleMovesThroughThePeriodsItSkipped) {
  const double t0 = 100.0;
  const double first = sample_at(t0);
  // 7 periods late (14 ms, as a starved emulator's thread was measured): 8 periods of physics.
  EXPECT_NEAR(sample_at(t0 + 8 * kDt), first + 8 * kDt, 1e-9);
  EXPECT_NEAR(sample_at(t0 + 9 * kDt), first + 9 * kDt, 1e-9);
}

TEST_F(CellSourceTime, AVeryLateCycleCatchesUpAtMostTheCap) {
  const double t0 = 100.0;
  const double first = sample_at(t0);
  // A second late (a stalled process): kMaxCatchUpPeriods (100 ms) at most, then on time again.
  const double late = sample_at(t0 + 500 * kDt);
  EXPECT_NEAR(late, first + CellSource::kMaxCatchUpPeriods * kDt, 1e-9);
  EXPECT_NEAR(sample_at(t0 + 501 * kDt), late + kDt, 1e-9);
}

}  // namespace
}  // namespace smp::ursim
