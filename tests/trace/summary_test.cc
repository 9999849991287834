#include "smp/trace/summary.h"

#include <gtest/gtest.h>

#include "smp/control/lockstep.h"
#include "smp/skill/loader.h"
#include "support/scripted_run.h"

namespace smp {
namespace {

TEST(Summary, SaysWhatTheRunDidAsJson) {
  test::ScriptedRun run;
  run_lockstep(run.cycle, run.robot, 60.0);
  RunSummary s = summarize(run.skill);
  s.seed = 7;
  EXPECT_EQ(s.result, "success");
  EXPECT_EQ(s.final_state, "mated");
  ASSERT_EQ(s.transitions.size(), 3u);
  EXPECT_EQ(s.transitions[2].event, "mated.goal");
  ASSERT_TRUE(s.goal_time_s);
  EXPECT_EQ(*s.goal_time_s, s.transitions[2].t);
  const std::string j = to_json(s);
  EXPECT_NE(j.find("\"result\": \"success\""), std::string::npos);
  EXPECT_NE(j.find("\"seated\": null"), std::string::npos);
  EXPECT_NE(j.find("{\"t\": "), std::string::npos);
  EXPECT_NE(j.find("\"from\": \"insert\", \"to\": \"mated\", \"event\": \"mated.goal\""), std::string::npos) << j;
}

TEST(Summary, EscapesText) {
  RunSummary s;
  s.reason = "a \"quoted\"\nreason";
  EXPECT_NE(to_json(s).find("\"reason\": \"a \\\"quoted\\\"\\nreason\""), std::string::npos);
}

TEST(Summary, SaysWhatTheTraceRecordedAndLostWhenItIsKnown) {
  RunSummary s;
  EXPECT_EQ(to_json(s).find("\"trace\""), std::string::npos);
  s.trace = RunSummary::TraceStats{12345, 6};
  EXPECT_NE(to_json(s).find("\"trace\": {\"records\": 12345, \"dropped\": 6}"), std::string::npos)
      << to_json(s);
}

TEST(Summary, SaysWhatTheRealtimeRunnerMeasuredOnlyForARealtimeRun) {
  RunSummary s;
  EXPECT_EQ(to_json(s).find("\"realtime\""), std::string::npos);
  RealtimeResult r;
  r.cycles = 1000;
  r.overruns = 3;
  r.missed_periods = 2;
  r.max_cycle_time = 0.0015;
  r.max_lateness = 0.00025;
  r.realtime_scheduling = false;
  r.memory_locked = true;
  r.warnings = {"SCHED_FIFO priority 80 refused (Operation not permitted): ..."};
  s.realtime = r;
  const std::string j = to_json(s);
  EXPECT_NE(j.find("\"realtime\": {\"cycles\": 1000, \"overruns\": 3, \"missed_periods\": 2, "
                   "\"max_cycle_time_s\": 0.0015, \"max_lateness_s\": 0.00025,\n    "
                   "\"watchdog_fired\": false, \"watchdog_cycle\": null, "
                   "\"realtime_scheduling\": false, \"memory_locked\": true,\n    "
                   "\"warnings\": [\"SCHED_FIFO priority 80 refused (Operation not permitted): "
                   "...\"]}"),
            std::string::npos)
      << j;
}

}  // namespace
}  // namespace smp
