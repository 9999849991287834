// Pass 1: the YAML into a plain schema, structure checked, nothing resolved.
#include "pass_fixture.h"

namespace smp {
namespace {

using skill::TransitionKind;

const std::string kFile = R"(skill: s
description: a test
settings: {control_period: 2 ms}
parameters: {speed: 5 mm/s}
sensing:
  low_pass: {cutoff: 50 Hz}
  tare: {window: 0.2 s}
primitives:
  edge: {speed: $speed, type: guarded_move, direction: [0, 1, 0]}
states:
  seek:
    run: edge
    timeout: {to: done, after: 1 s}
    on:
      edge.contact: {to: done, when: false}
      edge.no_contact: done
  done: {final: success, reason: found}
initial: seek
)";

TEST_F(PassTest, ParseKeepsEverySectionAsWrittenInOrder) {
  const skill::SkillFileSchema s = parse(kFile);
  EXPECT_TRUE(messages().empty()) << d_.text();
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.description, "a test");
  ASSERT_TRUE(s.settings);
  EXPECT_TRUE(s.settings->IsMap());
  ASSERT_EQ(s.parameters.size(), 1u);
  EXPECT_EQ(s.parameters[0].name, "speed");
  EXPECT_EQ(s.parameters[0].value.Scalar(), "5 mm/s");  // no unit read yet
  // The sensing stages in the file's order (the chain's order is the definition's business).
  ASSERT_EQ(s.sensing.size(), 2u);
  EXPECT_EQ(s.sensing[0].name, "sensing.low_pass");
  EXPECT_EQ(s.sensing[0].what, "sensing 'low_pass'");
  EXPECT_EQ(s.sensing[0].role, skill::InstanceRole::kSensing);
  EXPECT_EQ(s.sensing[1].type, "tare");
  ASSERT_EQ(s.primitives.size(), 1u);
  const skill::PrimitiveSchema& edge = s.primitives[0];
  EXPECT_EQ(edge.role, skill::InstanceRole::kPrimitive);
  EXPECT_EQ(edge.type, "guarded_move");
  ASSERT_EQ(edge.body.size(), 2u);  // `type` is not a parameter
  EXPECT_EQ(edge.body[0].name, "speed");
  EXPECT_EQ(edge.body[0].value.Scalar(), "$speed");  // no parameter resolved yet
  EXPECT_EQ(edge.body[1].name, "direction");
  EXPECT_EQ(config::at("t.yaml", edge.name_node).line, 9);

  ASSERT_EQ(s.states.size(), 2u);
  const skill::StateSchema& seek = s.states[0];
  ASSERT_EQ(seek.run.size(), 1u);  // a single name is a list of one
  EXPECT_EQ(seek.run[0].Scalar(), "edge");
  // `timeout:` comes before `on:` in the file, so it is the first way out.
  ASSERT_EQ(seek.transitions.size(), 3u);
  EXPECT_EQ(seek.transitions[0].kind, TransitionKind::kTimeout);
  EXPECT_EQ(seek.transitions[0].label, "seek/timeout");
  ASSERT_EQ(seek.transitions[0].limit.size(), 1u);
  EXPECT_EQ(seek.transitions[0].limit[0].shown, "after");
  EXPECT_EQ(seek.transitions[0].to->Scalar(), "done");
  EXPECT_EQ(seek.transitions[1].kind, TransitionKind::kEvent);
  EXPECT_EQ(seek.transitions[1].instance, "edge");
  EXPECT_EQ(seek.transitions[1].event, "contact");
  EXPECT_EQ(seek.transitions[1].when->Scalar(), "false");
  EXPECT_EQ(seek.transitions[2].label, "edge.no_contact");
  EXPECT_FALSE(seek.transitions[2].when);
  EXPECT_EQ(seek.transitions[2].to->Scalar(), "done");
  EXPECT_TRUE(s.states[1].final);
  EXPECT_TRUE(s.states[1].success);
  EXPECT_EQ(s.states[1].reason, "found");
  ASSERT_TRUE(s.initial);
  EXPECT_EQ(s.initial->Scalar(), "seek");
}

TEST_F(PassTest, ParseReportsTheStructureAndLeavesNamesTypesAndValuesAlone) {
  parse(R"(skill: s
primitve: {}
primitives:
  edge: {direction: [0, 1, 0]}
  push: {type: no_such_type, speed: 5 N}
states:
  seek:
    run: [nowhere]
    on:
      contact: done
      push.contact: {to: nowhere, wen: true}
      push.goal: {when: true}
    timeout: {to: nowhere}
    distance: {beyond: 1 mm, to: done, after: 1 s}
    final: sucess
  done: {final: success, reason: found, colour: red}
)");
  EXPECT_EQ(
      messages(),
      (std::vector<std::string>{
          "t.yaml:2:1: error: skill file: unknown key 'primitve'; did you mean 'primitives'?",
          "t.yaml:1:1: error: skill file: missing required key 'initial'",
          "t.yaml:4:3: error: primitive 'edge': missing required key 'type' (one of 'velocity', "
          "'dither', 'guarded_move', 'sweep', 'correlation', 'accommodation', 'orientation_hold', "
          "'hole_centering', 'spiral_search', 'force_limit', 'torque_limit', 'distance_limit', "
          "'rotation_limit' or 'timeout')",
          "t.yaml:15:12: error: state 'seek': 'final' expects 'success' or 'failure'; did you mean "
          "'success'?",
          "t.yaml:10:7: error: state 'seek': 'on': 'contact' should be PRIMITIVE.EVENT, e.g. "
          "'edge.contact'",
          "t.yaml:11:35: error: state 'seek': 'on': 'push.contact': unknown key 'wen'; did you "
          "mean "
          "'when'?",
          "t.yaml:12:7: error: state 'seek': 'on': 'push.goal': missing required key 'to'",
          "t.yaml:13:5: error: state 'seek': 'timeout': missing required key 'after'",
          "t.yaml:14:40: error: state 'seek': 'distance': unknown key 'after'; expected 'beyond', "
          "'direction', 'frame' or 'to'",
          "t.yaml:16:41: error: state 'done': unknown key 'colour'; expected 'run', 'on', "
          "'timeout', "
          "'distance', 'final', 'reason' or 'description'",
      }));
}

TEST_F(PassTest, ParseRefusesARootThatIsNotAMapping) {
  const auto root = config::parse_yaml("- a\n- b\n", "t.yaml", d_);
  ASSERT_TRUE(root);
  EXPECT_FALSE(skill::parse_skill_file(*root, c_));
  EXPECT_EQ(messages(),
            (std::vector<std::string>{
                "t.yaml:1:1: error: a skill file is a mapping with the keys 'skill', 'primitives', "
                "'states' and 'initial'"}));
}

}  // namespace
}  // namespace smp
