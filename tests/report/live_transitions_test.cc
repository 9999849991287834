#include "smp/report/live_transitions.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "smp/control/lockstep.h"
#include "support/alloc_counter.h"
#include "support/scripted_run.h"

namespace smp {
namespace {

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  return text;
}

// The scripted skill runs on its own thread, publishing after every cycle and pausing after each
// transition so that the printer thread prints while it runs: every transition is printed once,
// in order, after the start line, with the text of a single-threaded run's lines (CI runs this
// under ThreadSanitizer).
TEST(LiveTransitions, PrintsEveryTransitionOnceInOrderFromAnotherThread) {
  test::ScriptedRun run;
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    report::LiveTransitions live(run.skill, out);
    std::thread cycle_thread([&] {
      std::size_t seen = 0;
      run_lockstep(run.cycle, run.robot, 60.0, [&](const ControlCycle& c) {
        live.publish(c);
        if (c.skill().transitions().size() == seen) return;
        seen = c.skill().transitions().size();  // let the printer (every 20 ms) print it now
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
      });
    });
    cycle_thread.join();
    live.finish();
  }
  ASSERT_GE(run.skill.transitions().size(), 3u);  // the scripted skill goes through its states
  std::string expected = report::start_line(run.definition, run.cycle.skill_start_time());
  for (const skill::TransitionRecord& t : run.skill.transitions())
    expected += report::transition_line(run.definition, t);
  EXPECT_EQ(read_all(out), expected);
  std::fclose(out);
}

TEST(LiveTransitions, LinesGiveTheTimeTheStatesAndTheEvent) {
  test::ScriptedRun run;
  const skill::SkillDefinition& d = run.definition;
  skill::TransitionRecord t;
  t.t = 0.585;
  t.from = static_cast<std::uint16_t>(d.initial);
  t.to = static_cast<std::uint16_t>(d.initial == 0 ? 1 : 0);
  t.instance = 0;
  t.event = Event::kContact;
  EXPECT_EQ(report::transition_line(d, t), "     0.585 s  " + d.states[t.from].name + " -> " +
                                               d.states[t.to].name + " on " + d.instances[0].name +
                                               ".contact\n");
  EXPECT_EQ(report::start_line(d, 0.221), "     0.000 s  start in '" + d.states[d.initial].name +
                                              "' (sensor tared for 0.221 s)\n");
}

// publish() runs on the cycle's thread after every cycle: it allocates nothing (the printer
// thread's formatting is not counted: the counter is per thread).
TEST(LiveTransitions, PublishMakesNoHeapAllocation) {
  test::ScriptedRun run;
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  report::LiveTransitions live(run.skill, out);
  std::size_t allocations = 0, cycles = 0;
  run_lockstep(run.cycle, run.robot, 60.0, [&](const ControlCycle& c) {
    const test::AllocationScope scope;
    live.publish(c);
    allocations += scope.allocations();
    ++cycles;
  });
  live.finish();
  EXPECT_GT(cycles, 1000u);
  EXPECT_EQ(allocations, 0u);
  std::fclose(out);
}

TEST(LiveTransitions, PrintsNothingBeforeTheSkillStarts) {
  test::ScriptedRun run;
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    report::LiveTransitions live(run.skill, out);
    live.finish();
    live.finish();  // a second finish is harmless
  }
  EXPECT_EQ(read_all(out), "");
  std::fclose(out);
}

}  // namespace
}  // namespace smp
