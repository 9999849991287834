// The supervisor in the cycle, on the scripted cell behind a fault injector: a NaN in the
// sensor stops the robot in the cycle it appears (while the skill runs and while the tare
// settles), the phase is kFaulted, the summary says what tripped, and nothing allocates.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "smp/control/lockstep.h"
#include "support/fault_injector.h"
#include "smp/trace/summary.h"
#include "support/alloc_counter.h"
#include "support/scripted_run.h"

namespace smp {
namespace {

struct FaultedRun {
  explicit FaultedRun(const Injection& j, const SupervisorLimits& limits = SupervisorLimits())
      : definition(test::load_scripted_skill()),
        sensing(definition.sensing),
        skill(definition),
        injector(robot, 100000),
        cycle(injector, sensing, skill, 2.0, limits) {
    injector.add(j);
  }
  skill::SkillDefinition definition;
  skill::SensingChain sensing;
  skill::SkillMachine skill;
  test::ScriptedRobot robot;
  FaultInjector injector;
  ControlCycle cycle;
};

TEST(CycleFault, NaNWhileRunningStopsInThatCycle) {
  FaultedRun run(
      {.kind = InjectionKind::kNaN, .channel = InjectionChannel::kFz, .start = 500, .duration = 1});
  const LockstepResult r = run_lockstep(run.cycle, run.injector, 60.0);
  EXPECT_TRUE(r.faulted);
  EXPECT_FALSE(r.finished);
  EXPECT_EQ(run.cycle.phase(), CyclePhase::kFaulted);
  const FaultRecord& f = run.cycle.supervisor().fault();
  EXPECT_EQ(f.kind, FaultKind::kNonFiniteSensing);
  EXPECT_EQ(f.channel, FaultChannel::kRawFz);
  EXPECT_EQ(f.cycle, 500);
  EXPECT_EQ(run.injector.injections()[0].started_cycle, 500);
  EXPECT_EQ(r.cycles, 501);  // the run ended with the faulted cycle
  EXPECT_EQ(run.injector.non_finite_commands(), 0);
  EXPECT_EQ(run.injector.last_command().vector, Vec6::Zero());
  // The cycle before was moving (the skill runs from 0.2 s on).
  const auto log = run.injector.command_log();
  ASSERT_EQ(log.size(), 501u);
  EXPECT_NE(log[499].vector, Vec6::Zero());

  const RunSummary s = summarize(run.cycle);
  EXPECT_EQ(s.result, "failure");
  ASSERT_TRUE(s.fault);
  EXPECT_EQ(s.fault->kind, "non_finite_sensing");
  EXPECT_EQ(s.fault->channel, "raw.fz");
  // In the skill's time, as the transitions: the cycle's 0.5 s less the tare's settling.
  EXPECT_DOUBLE_EQ(s.fault->t, 0.5 - run.cycle.skill_start_time());
  EXPECT_GT(run.cycle.skill_start_time(), 0.1);
  EXPECT_FALSE(s.fault->settling);
  EXPECT_EQ(s.reason,
            fmt::format("supervisor fault non_finite_sensing on raw.fz (nan) at t = {:.3f} s",
                        0.5 - run.cycle.skill_start_time()));
  const auto j = nlohmann::json::parse(to_json(s))["fault"];
  EXPECT_EQ(j["kind"], "non_finite_sensing");
  EXPECT_EQ(j["channel"], "raw.fz");
  EXPECT_EQ(j["cycle"], 500);
  EXPECT_EQ(j["settling"], false);
  EXPECT_TRUE(j["value"].is_null());  // NaN
  ASSERT_EQ(j["raw_wrench"].size(), 6u);
  EXPECT_TRUE(j["raw_wrench"][2].is_null());                   // fz
  for (int i : {3, 4, 5}) EXPECT_EQ(j["raw_wrench"][i], 0.0);  // tx, ty, tz
  EXPECT_EQ(j["wrench"].size(), 6u);
}

TEST(CycleFault, NaNWhileTheTareSettlesFaultsBeforeTheSkillStarts) {
  FaultedRun run({.kind = InjectionKind::kPosInf,
                  .channel = InjectionChannel::kVy,
                  .start = 50,
                  .duration = 1});
  run_lockstep(run.cycle, run.injector, 60.0);
  EXPECT_EQ(run.cycle.phase(), CyclePhase::kFaulted);
  EXPECT_EQ(run.cycle.supervisor().fault().cycle, 50);
  EXPECT_EQ(run.cycle.supervisor().fault().channel, FaultChannel::kTwistVy);
  EXPECT_EQ(run.skill.bus().cycle, 0);  // never started
  EXPECT_FALSE(run.cycle.skill_started());
  const RunSummary s = summarize(run.cycle);
  ASSERT_TRUE(s.fault);
  EXPECT_TRUE(s.fault->settling);
  EXPECT_DOUBLE_EQ(s.fault->t, 0.05);
  EXPECT_EQ(s.reason,
            "supervisor fault non_finite_sensing on twist.vy (inf) at t = 0.050 s (while settling, "
            "before the skill started)");
  EXPECT_EQ(run.injector.non_finite_commands(), 0);
}

TEST(CycleFault, NoFaultRunsToSuccessAsBefore) {
  FaultedRun run(
      {.kind = InjectionKind::kStepBias, .channel = InjectionChannel::kTx, .start = 1000000});
  const LockstepResult r = run_lockstep(run.cycle, run.injector, 60.0);
  EXPECT_TRUE(r.finished);
  EXPECT_TRUE(run.skill.succeeded());
  EXPECT_FALSE(run.cycle.supervisor().faulted());
  EXPECT_EQ(summarize(run.cycle).result, "success");
  EXPECT_FALSE(summarize(run.cycle).fault);
}

TEST(CycleFault, ADropoutHoldsThenFaultsStale) {
  FaultedRun run({.kind = InjectionKind::kDropout, .start = 600});
  run_lockstep(run.cycle, run.injector, 60.0);
  const FaultRecord& f = run.cycle.supervisor().fault();
  EXPECT_EQ(f.kind, FaultKind::kStaleSensor);
  // The scripted sensor samples every cycle: the last new sample is 599; the hold starts when
  // more than 10 ms passed (cycle 610), the fault when more than 20 ms did (620).
  EXPECT_EQ(f.cycle, 620);
  const auto log = run.injector.command_log();
  EXPECT_NE(log[609].vector, Vec6::Zero());
  for (std::size_t k = 610; k < log.size(); ++k) EXPECT_EQ(log[k].vector, Vec6::Zero()) << k;
}

TEST(CycleFault, TheFaultingCycleAllocatesNothing) {
  FaultedRun run(
      {.kind = InjectionKind::kNaN, .channel = InjectionChannel::kX, .start = 3000, .duration = 5});
  test::AllocationScope scope;
  for (int k = 0; k < 5000 && !run.cycle.ended(); ++k) {
    run.cycle.step();
    run.injector.advance(1e-3);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(run.cycle.supervisor().fault().cycle, 3000);
}

}  // namespace
}  // namespace smp
