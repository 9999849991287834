#include "smp/skill/loader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "smp/primitives/correlation.h"

namespace smp {
namespace {

std::string source_path(const std::string& relative) { return std::string(SMP_SOURCE_DIR) + "/" + relative; }

const skill::InstanceDef& instance(const skill::SkillDefinition& s, const std::string& name) {
  for (const skill::InstanceDef& i : s.instances) {
    if (i.name == name) return i;
  }
  throw std::runtime_error("no instance " + name);
}

TEST(Loader, LoadsTheDConnectorSkill) {
  const skill::SkillLoad r = skill::load_skill_file(source_path("skills/dconnector_9pin.yaml"));
  ASSERT_TRUE(r.skill) << r.diagnostics.text();
  EXPECT_TRUE(r.diagnostics.all().empty()) << r.diagnostics.text();
  const skill::SkillDefinition& s = *r.skill;
  EXPECT_EQ(s.name, "dconnector_9pin");
  EXPECT_EQ(s.states[s.initial].name, "find_edge");
  // Units converted to SI, parameter references resolved.
  const skill::InstanceDef& edge = instance(s, "edge");
  bool saw_speed = false;
  for (const auto& [index, value] : edge.values) {
    if (edge.info->params[index].name == "speed") {
      saw_speed = true;
      EXPECT_DOUBLE_EQ(std::get<double>(value), 5e-3);
    }
  }
  EXPECT_TRUE(saw_speed);
  EXPECT_EQ(instance(s, "mated").bindings.size(), 1u);
  EXPECT_TRUE(s.sensing.tare && s.sensing.low_pass && !s.sensing.gravity);
}

TEST(Loader, OverridesReplaceParametersAndAreChecked) {
  const skill::SkillLoad off = skill::load_skill_file(source_path("skills/dconnector_9pin.yaml"),
                                                      {{"goal_detection", "false"}});
  ASSERT_TRUE(off.skill) << off.diagnostics.text();
  // The goal transition is gone; the 'mated' state is now unreachable (a warning, not an error).
  for (const skill::StateDef& st : off.skill->states) {
    for (const skill::TransitionDef& t : st.transitions) EXPECT_NE(t.label, "mated.goal");
  }
  EXPECT_NE(off.diagnostics.text().find("warning: state 'mated' is unreachable"), std::string::npos)
      << off.diagnostics.text();

  const skill::SkillLoad bad = skill::load_skill_file(source_path("skills/dconnector_9pin.yaml"),
                                                      {{"goal_detction", "false"}});
  EXPECT_FALSE(bad.skill);
  EXPECT_EQ(bad.diagnostics.all().at(0).text(),
            "--set goal_detction=false: error: unknown skill parameter 'goal_detction'; did you mean 'goal_detection'?");

  const skill::SkillLoad wrong = skill::load_skill_file(source_path("skills/dconnector_9pin.yaml"),
                                                        {{"approach_speed", "5 N"}});
  ASSERT_FALSE(wrong.skill);
  EXPECT_NE(wrong.diagnostics.text().find("got a force ('5 N') (from --set approach_speed=5 N)"), std::string::npos)
      << wrong.diagnostics.text();
}

TEST(Loader, ReportsEveryErrorNotOnlyTheFirst) {
  const std::string text = R"(skill: s
primitives:
  a: {type: velocity, linear: [0, 0, 5 N]}
  b: {type: dither, frequency: -1 Hz, linear_amplitude: [1 mm/s, 0, 0]}
states:
  go: {run: [a, c], timeout: {after: 1 s, to: end}}
  end: {final: success, reason: done}
initial: go
)";
  const skill::SkillLoad r = skill::load_skill_text(text, "multi.yaml");
  EXPECT_FALSE(r.skill);
  ASSERT_EQ(r.diagnostics.error_count(), 3) << r.diagnostics.text();
  EXPECT_EQ(r.diagnostics.all()[0].text(),
            "multi.yaml:3:38: error: primitive 'a' (velocity): 'linear'[2]: expected a velocity such as "
            "'5 mm/s', got a force ('5 N')");
  EXPECT_EQ(r.diagnostics.all()[1].text(),
            "multi.yaml:4:32: error: primitive 'b' (dither): 'frequency' = -1 Hz is out of range (0, 100] Hz");
  EXPECT_EQ(r.diagnostics.all()[2].text(),
            "multi.yaml:6:17: error: state 'go': undefined primitive 'c'");
}

TEST(Loader, ADuplicateKeyInAPrimitiveIsReportedOnce) {
  const skill::SkillLoad r = skill::load_skill_text(R"(skill: s
primitives:
  v: {type: velocity, frame: tool, frame: task}
states:
  go: {run: [v], timeout: {after: 1 s, to: end}}
  end: {final: success, reason: done}
initial: go
)",
                                                    "dup.yaml");
  ASSERT_EQ(r.diagnostics.error_count(), 1) << r.diagnostics.text();
  EXPECT_EQ(r.diagnostics.all()[0].text(), "dup.yaml:3:36: error: primitive 'v': duplicate key 'frame' (first at line 3)");
}

// A typo in a primitive's type is one error, at the type: the states that run the instance,
// wait for its events or bind it are not reported again, and the parameters its body names are
// not "never used" (issue 16: one typo gave a screen of undefined-primitive errors).
TEST(Loader, ATypeTypoIsOneErrorNotACascade) {
  std::ifstream in(source_path("skills/dsub.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string skill = text.str();
  for (std::size_t at = skill.find("type: dither"); at != std::string::npos;
       at = skill.find("type: dither", at))
    skill.replace(at, 12, "type: dithr");
  const skill::SkillLoad r = skill::load_skill_text(skill, "dsub.yaml");
  ASSERT_FALSE(r.skill);
  ASSERT_EQ(r.diagnostics.all().size(), 4u) << r.diagnostics.text();  // twist, wiggle, two wide
  for (const Diagnostic& d : r.diagnostics.all())
    EXPECT_NE(d.text().find("unknown primitive type 'dithr'; did you mean 'dither'?"),
              std::string::npos)
        << d.text();
}

TEST(Events, NamesRoundTrip) {
  for (int e = 0; e < static_cast<int>(Event::kCount); ++e) {
    EXPECT_EQ(event_from_name(event_name(static_cast<Event>(e))), static_cast<Event>(e));
  }
  EXPECT_FALSE(event_from_name("contakt"));
  EXPECT_EQ(event_names({Event::kGoal, Event::kContact}), (std::vector<std::string>{"contact", "goal"}));
}

}  // namespace
}  // namespace smp

namespace smp {
namespace {

// Issue 13: an error in an aliased value is at the alias's use, and says where its anchor is.
TEST(Loader, AnAliasErrorIsAtItsUseNotAtItsAnchor) {
  const std::string text =
      "skill: a\n"
      "initial: go\n"
      "primitives:\n"
      "  move:\n"
      "    type: velocity\n"
      "    linear: &s [0, 0, 5 mm/s]\n"
      "  move2:\n"
      "    type: velocity\n"
      "    angular: *s\n"
      "states:\n"
      "  go: {run: [move, move2], on: {move2.done: end}}\n"
      "  end: {final: success, reason: ok}\n";
  const skill::SkillLoad r = skill::load_skill_text(text, "alias.yaml");
  ASSERT_FALSE(r.skill);
  ASSERT_GE(r.diagnostics.all().size(), 1u);
  EXPECT_EQ(r.diagnostics.all()[0].text(),
            "alias.yaml:9:5: error: primitive 'move2' (velocity): 'angular'[2]: expected an "
            "angular velocity such as '3 deg/s', got a velocity ('5 mm/s') (the value of an "
            "alias; its anchor is at line 6, column 13)");
}

}  // namespace
}  // namespace smp
