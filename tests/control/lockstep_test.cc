#include "smp/control/lockstep.h"

#include <gtest/gtest.h>

#include "support/scripted_run.h"

namespace smp {
namespace {

// A stop flag (what a signal handler sets) ends the run at the next cycle boundary: the cycle
// that set it is the last one stepped.
TEST(Lockstep, StopsAtTheCycleBoundaryAfterTheStopFlagIsSet) {
  test::ScriptedRun run;
  volatile std::sig_atomic_t stop = 0;
  std::int64_t observed = 0;
  const LockstepResult r = run_lockstep(
      run.cycle, run.robot, 60.0,
      [&](const ControlCycle& c) {
        ++observed;
        if (c.cycles() == 500) stop = SIGTERM;
      },
      &stop);
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.finished);
  EXPECT_FALSE(r.faulted);
  EXPECT_EQ(r.cycles, 500);
  EXPECT_EQ(observed, 500);
}

TEST(Lockstep, RunsToTheEndWhenTheStopFlagStaysClear) {
  test::ScriptedRun run;
  volatile std::sig_atomic_t stop = 0;
  const LockstepResult r = run_lockstep(run.cycle, run.robot, 60.0, {}, &stop);
  EXPECT_FALSE(r.stopped);
  EXPECT_TRUE(r.finished);
}

}  // namespace
}  // namespace smp
