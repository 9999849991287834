// Pass 3c: state names, run lists, transitions and final-state rules resolved.
#include "pass_fixture.h"

namespace smp {
namespace {

TEST_F(PassTest, ResolveStatesGivesIndicesWithTheHiddenInstancesAfterTheListedOnes) {
  const auto schema = parse_and_read_instances(R"(skill: s
parameters: {goal: false}
primitives:
  wiggle: {type: dither, linear_amplitude: [4 mm/s, 0, 0], frequency: 0.7 Hz}
  edge: {type: guarded_move, direction: [0, 1, 0]}
states:
  seek:
    run: [edge, wiggle]
    timeout: {after: 1 s, to: failed}
    on:
      edge.contact: done
      edge.no_contact: {to: failed, when: $goal}
  done: {final: success, reason: found}
  failed: {final: failure, reason: lost}
initial: seek
)");
  skill::resolve_states(schema, c_, def_);
  EXPECT_TRUE(messages().empty()) << d_.text();
  ASSERT_EQ(def_.states.size(), 3u);
  const skill::StateDef& seek = def_.states[0];
  EXPECT_EQ(seek.run, (std::vector<std::size_t>{1, 0, 2}));  // edge, wiggle, then seek/timeout
  ASSERT_EQ(seek.transitions.size(), 2u);                    // `when: false` leaves the third out
  EXPECT_EQ(seek.transitions[0].instance, 2u);
  EXPECT_EQ(seek.transitions[0].event, Event::kTimeout);
  EXPECT_EQ(seek.transitions[0].target, 2u);
  EXPECT_EQ(seek.transitions[0].label, "seek/timeout");
  EXPECT_EQ(seek.transitions[0].where.line, 9);
  EXPECT_EQ(seek.transitions[1].instance, 1u);
  EXPECT_EQ(seek.transitions[1].event, Event::kContact);
  EXPECT_EQ(seek.transitions[1].target, 1u);
  EXPECT_EQ(seek.transitions[1].label, "edge.contact");
  EXPECT_TRUE(def_.states[1].final && def_.states[1].success);
  EXPECT_TRUE(def_.states[2].final && !def_.states[2].success);
  EXPECT_EQ(def_.states[2].reason, "lost");
  EXPECT_EQ(def_.initial, 0u);
}

TEST_F(PassTest, ResolveStatesReportsNamesEventsAndFinalRules) {
  const auto schema = parse_and_read_instances(R"(skill: s
primitives:
  edge: {type: guarded_move, direction: [0, 1, 0]}
  wiggle: {type: dither, linear_amplitude: [4 mm/s, 0, 0], frequency: 0.7 Hz}
states:
  seek:
    run: [edge, edge, seek/timeout, edg]
    timeout: {after: 1 s, to: don}
    on:
      edge.goal: done
      wiggle.contact: done
      seek/timeout.timeout: done
  done: {final: success, run: [wiggle]}
initial: seeek
)");
  skill::resolve_states(schema, c_, def_);
  EXPECT_EQ(
      messages(),
      (std::vector<std::string>{
          "t.yaml:7:17: error: state 'seek': primitive 'edge' is listed twice",
          // The hidden instances are the loader's: a file cannot name them.
          "t.yaml:7:23: error: state 'seek': undefined primitive 'seek/timeout'",
          "t.yaml:7:37: error: state 'seek': undefined primitive 'edg'; did you mean 'edge'?",
          "t.yaml:8:31: error: state 'seek': 'timeout': 'to': undefined state 'don'; did you mean "
          "'done'?",
          "t.yaml:10:7: error: state 'seek': 'on': a guarded_move never raises 'goal'; it raises "
          "'contact', 'contact_lost', 'over_force' or 'no_contact'",
          "t.yaml:11:7: error: state 'seek': 'on': a dither never raises 'contact'; it raises no "
          "events",
          "t.yaml:12:7: error: state 'seek': 'on': undefined primitive 'seek/timeout'",
          "t.yaml:13:3: error: state 'done': a final state runs no primitives and has no "
          "transitions "
          "(the robot stops there)",
          "t.yaml:13:3: error: state 'done': a final state needs a 'reason' (said when the skill "
          "ends "
          "there)",
          "t.yaml:14:10: error: initial: undefined state 'seeek'; did you mean 'seek'?",
      }));
}

}  // namespace
}  // namespace smp
