// Pass 2: `timeout:` and `distance:` into hidden instances and transitions on their events.
#include "pass_fixture.h"

namespace smp {
namespace {

using skill::TransitionKind;

TEST_F(PassTest, DesugarTurnsTimeoutAndDistanceIntoHiddenInstancesInDeclarationOrder) {
  skill::SkillFileSchema s = parse(R"(skill: s
primitives:
  edge: {type: guarded_move, direction: [0, 1, 0]}
states:
  seek:
    run: [edge]
    distance: {beyond: 20 mm, direction: [0, 0, -1], frame: task, to: done}
    on: {edge.contact: done}
    timeout: {after: 10 s, to: done}
  done: {final: success, reason: found}
initial: seek
)");
  ASSERT_TRUE(messages().empty()) << d_.text();
  skill::desugar(s);
  EXPECT_TRUE(messages().empty());  // desugar has nothing to say

  // The user's instance first, then the hidden ones in the order the state declares them.
  ASSERT_EQ(s.primitives.size(), 3u);
  EXPECT_EQ(s.primitives[0].name, "edge");
  const skill::PrimitiveSchema& distance = s.primitives[1];
  EXPECT_EQ(distance.role, skill::InstanceRole::kHidden);
  EXPECT_EQ(distance.name, "seek/distance");
  EXPECT_EQ(distance.type, "distance_limit");
  EXPECT_EQ(distance.what, "state 'seek': 'distance'");
  ASSERT_EQ(distance.body.size(), 3u);  // `to` is the transition's, not a parameter
  EXPECT_EQ(distance.body[0].name, "limit");
  EXPECT_EQ(distance.body[0].shown, "beyond");
  EXPECT_EQ(distance.body[1].name, "direction");
  EXPECT_EQ(distance.body[2].name, "frame");
  const skill::PrimitiveSchema& timeout = s.primitives[2];
  EXPECT_EQ(timeout.name, "seek/timeout");
  EXPECT_EQ(timeout.type, "timeout");
  ASSERT_EQ(timeout.body.size(), 1u);
  EXPECT_EQ(timeout.body[0].name, "duration");
  EXPECT_EQ(timeout.body[0].shown, "after");
  EXPECT_EQ(timeout.body[0].value.Scalar(), "10 s");

  const skill::StateSchema& seek = s.states[0];
  EXPECT_EQ(seek.hidden_run, (std::vector<std::string>{"seek/distance", "seek/timeout"}));
  ASSERT_EQ(seek.run.size(), 1u);  // the file's run list stays as written
  ASSERT_EQ(seek.transitions.size(), 3u);
  for (const skill::TransitionSchema& t : seek.transitions) {
    EXPECT_EQ(t.kind, TransitionKind::kEvent);
    EXPECT_TRUE(t.limit.empty());
  }
  EXPECT_EQ(seek.transitions[0].instance, "seek/distance");
  EXPECT_EQ(seek.transitions[0].event, "limit");
  EXPECT_TRUE(seek.transitions[0].hidden);
  EXPECT_EQ(seek.transitions[1].instance, "edge");
  EXPECT_FALSE(seek.transitions[1].hidden);
  EXPECT_EQ(seek.transitions[2].instance, "seek/timeout");
  EXPECT_EQ(seek.transitions[2].event, "timeout");
  EXPECT_EQ(seek.transitions[2].label, "seek/timeout");
  EXPECT_EQ(seek.transitions[2].to->Scalar(), "done");
  EXPECT_TRUE(s.states[1].hidden_run.empty());
}

TEST_F(PassTest, DesugarLeavesAFileWithoutSugarAsItWas) {
  skill::SkillFileSchema s = parse(R"(skill: s
primitives: {edge: {type: guarded_move, direction: [0, 1, 0]}}
states:
  seek: {run: [edge], on: {edge.contact: done}}
  done: {final: success, reason: found}
initial: seek
)");
  skill::desugar(s);
  EXPECT_EQ(s.primitives.size(), 1u);
  EXPECT_TRUE(s.states[0].hidden_run.empty());
  ASSERT_EQ(s.states[0].transitions.size(), 1u);
  EXPECT_FALSE(s.states[0].transitions[0].hidden);
}

}  // namespace
}  // namespace smp
