#include "smp/trace/summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "smp/control/lockstep.h"
#include "smp/skill/loader.h"
#include "support/scripted_run.h"

namespace smp {
namespace {

using nlohmann::json;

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
  const json j = json::parse(to_json(s));
  EXPECT_EQ(j["result"], "success");
  EXPECT_EQ(j["final_state"], "mated");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_TRUE(j["seated"].is_null());
  EXPECT_TRUE(j["insertion_depth_m"].is_null());
  ASSERT_TRUE(j.contains("part_left_gripper_s"));
  EXPECT_TRUE(j["part_left_gripper_s"].is_null());            // no world: no ground truth
  EXPECT_EQ(j["goal_time_s"].get<double>(), *s.goal_time_s);  // the same double
  ASSERT_EQ(j["transitions"].size(), 3u);
  const json& goal = j["transitions"][2];
  EXPECT_EQ(goal["t"].get<double>(), s.transitions[2].t);
  EXPECT_EQ(goal["from"], "insert");
  EXPECT_EQ(goal["to"], "mated");
  EXPECT_EQ(goal["event"], "mated.goal");
  EXPECT_FALSE(j.contains("fault"));
}

TEST(Summary, WritesFieldsInTheirOrderAndDoublesThatReadBackTheSame) {
  RunSummary s;
  s.sim_time_s = 0.1 + 0.2;  // 0.30000000000000004
  s.peak_force_n = 1.0 / 3.0;
  s.wall_time_s = NAN;
  s.seated = true;
  const std::string text = to_json(s);
  const json j = json::parse(text);
  EXPECT_EQ(j["sim_time_s"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(j["peak_force_n"].get<double>(), 1.0 / 3.0);
  EXPECT_TRUE(j["wall_time_s"].is_null());  // not finite
  EXPECT_EQ(j["seated"], true);
  EXPECT_LT(text.find("\"skill\""), text.find("\"result\""));
  EXPECT_LT(text.find("\"seated\""), text.find("\"transitions\""));
  EXPECT_EQ(text.back(), '\n');
}

TEST(Summary, EscapesText) {
  RunSummary s;
  s.reason = "a \"quoted\"\nreason";
  EXPECT_EQ(json::parse(to_json(s))["reason"], "a \"quoted\"\nreason");
  s.reason = std::string("bad \xff byte");  // not UTF-8: replaced, not thrown
  EXPECT_EQ(json::parse(to_json(s))["reason"], "bad \xef\xbf\xbd byte");
}

TEST(Summary, SaysWhatTheTraceRecordedAndLostWhenItIsKnown) {
  RunSummary s;
  EXPECT_FALSE(json::parse(to_json(s)).contains("trace"));
  s.trace = RunSummary::TraceStats{12345, 6};
  const json j = json::parse(to_json(s));
  EXPECT_EQ(j["trace"]["records"], 12345);
  EXPECT_EQ(j["trace"]["dropped"], 6);
}

TEST(Summary, SaysWhatTheRealtimeRunnerMeasuredOnlyForARealtimeRun) {
  RunSummary s;
  EXPECT_FALSE(json::parse(to_json(s)).contains("realtime"));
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
  const json j = json::parse(to_json(s))["realtime"];
  EXPECT_EQ(j["cycles"], 1000);
  EXPECT_EQ(j["overruns"], 3);
  EXPECT_EQ(j["missed_periods"], 2);
  EXPECT_EQ(j["max_cycle_time_s"].get<double>(), 0.0015);
  EXPECT_EQ(j["max_lateness_s"].get<double>(), 0.00025);
  EXPECT_EQ(j["watchdog_fired"], false);
  EXPECT_TRUE(j["watchdog_cycle"].is_null());
  EXPECT_EQ(j["realtime_scheduling"], false);
  EXPECT_EQ(j["memory_locked"], true);
  EXPECT_EQ(j["warnings"],
            json::array({"SCHED_FIFO priority 80 refused (Operation not permitted): ..."}));
  s.realtime->watchdog_fired = true;
  s.realtime->watchdog_cycle = 42;
  EXPECT_EQ(json::parse(to_json(s))["realtime"]["watchdog_cycle"], 42);
}

// The goal time is when the skill declared success, whichever event took it there (the pegs'
// skills end on a distance limit, not a correlation); a failure has none.
TEST(Summary, TheGoalTimeIsWhenTheSkillEnteredSuccessByAnyEvent) {
  for (const bool success : {true, false}) {
    const std::string text =
        std::string(
            "skill: waits\nprimitives:\n  wait: {type: timeout, duration: 0.25 s}\n"
            "states:\n  hold:\n    run: [wait]\n    on:\n      wait.timeout: ") +
        (success ? "done" : "failed") +
        "\n  done: {final: success, reason: waited}\n  failed: {final: failure, reason: gave up}\n"
        "initial: hold\n";
    skill::SkillLoad load = skill::load_skill_text(text, "waits.yaml");
    ASSERT_TRUE(load.skill) << load.diagnostics.text();
    skill::SensingChain sensing(load.skill->sensing);
    skill::SkillMachine skill(*load.skill);
    test::ScriptedRobot robot;
    ControlCycle cycle(robot, sensing, skill);
    run_lockstep(cycle, robot, 5.0);
    const RunSummary s = summarize(skill);
    ASSERT_EQ(s.transitions.size(), 1u);
    EXPECT_EQ(s.transitions[0].event, "wait.timeout");
    if (success) {
      ASSERT_TRUE(s.goal_time_s);
      EXPECT_EQ(*s.goal_time_s, s.transitions[0].t);
      EXPECT_NEAR(*s.goal_time_s, 0.25, 2e-3);
    } else {
      EXPECT_FALSE(s.goal_time_s);
    }
  }
}

}  // namespace
}  // namespace smp
