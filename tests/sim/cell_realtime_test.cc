// The simulated cell on the real-time runner: halt() stops the servo whatever is written after
// it, and a run paced in wall-clock time is the lockstep run (the physics advances one period
// per cycle either way), with the runner's counts in its summary. Functional only: no timing.
#include <gtest/gtest.h>

#include <string>

#include "smp/sim/cell_run.h"
#include "smp/sim/world_file.h"
#include "smp/skill/loader.h"

namespace smp::sim {
namespace {

TEST(CellHalt, StopsTheServoAndIgnoresLaterCommands) {
  WorldConfig c;
  c.start.position = Vec3(0, 0, 0.05);  // free space
  Cell cell(c);
  const Twist down(Vec3(0, 0, -0.01), Vec3::Zero());  // m/s, tool frame
  cell.write(down);
  cell.advance(0.2);
  EXPECT_LT(cell.servo().commanded().linear().z(), -0.009);
  cell.halt();
  EXPECT_TRUE(cell.halted());
  cell.advance(0.2);  // decelerates within the servo's limits, even without a write
  EXPECT_EQ(cell.servo().reference().vector.norm(), 0.0);
  cell.write(down);  // ignored
  cell.advance(0.2);
  EXPECT_EQ(cell.servo().reference().vector.norm(), 0.0);
  EXPECT_EQ(cell.servo().commanded().vector.norm(), 0.0);
}

struct Inputs {
  skill::SkillDefinition skill;
  WorldConfig world;
};

Inputs dconnector() {
  const std::string root = SMP_SOURCE_DIR;
  skill::SkillLoad s = skill::load_skill_file(root + "/skills/dconnector_9pin.yaml");
  if (!s.skill) throw std::runtime_error(s.diagnostics.text());
  WorldLoad w = load_world_file(root + "/worlds/dconnector_9pin.yaml");
  if (!w.world) throw std::runtime_error(w.diagnostics.text());
  return {std::move(*s.skill), *w.world};
}

TEST(CellRealtime, APacedRunIsTheLockstepRunWithTheRunnersCounts) {
  Inputs in = dconnector();
  CellRun paced(in.skill, in.world);
  RealtimeOptions o;
  o.priority = 0;  // normal scheduling, memory not locked: not what this test is about
  o.lock_memory = false;
  o.watchdog_timeout = 2.0;  // s, generous: the machine may be shared
  o.max_cycles = 600;        // the tare and the start of the approach
  std::size_t ready = 0;
  const RunSummary r = paced.run_realtime(
      o, {}, [&](const RealtimeRunner& runner) { ready = runner.warnings().size() + 1; });
  EXPECT_EQ(ready, 1u);  // called once, before the run, with no warning asked for
  ASSERT_TRUE(r.realtime);
  EXPECT_EQ(r.realtime->cycles, 600);
  EXPECT_FALSE(r.realtime->watchdog_fired);
  EXPECT_FALSE(paced.cell().halted());
  EXPECT_EQ(r.result, "failure");  // the cycle limit, mid-skill

  CellRun lockstep(in.skill, in.world);
  lockstep.run(599.5e-3);  // s of simulated time: 600 cycles
  ASSERT_EQ(lockstep.cycle().cycles(), 600);
  EXPECT_EQ(paced.cell().steps(), lockstep.cell().steps());
  EXPECT_EQ(paced.cell().part_pose().position, lockstep.cell().part_pose().position);
  EXPECT_EQ(paced.skill().state(), lockstep.skill().state());
}

}  // namespace
}  // namespace smp::sim
