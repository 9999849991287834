#include "smp/skill/skill_settings.h"

#include <gtest/gtest.h>

#include "smp/config/yaml_text.h"

namespace smp::skill {
namespace {

struct Settings {
  skill::SkillDefinition def;
  Diagnostics d;
};

Settings read(const std::string& text, const std::string& parameter = "") {
  Settings s;
  const auto root = config::parse_yaml(text, "skill.yaml", s.d);
  EXPECT_TRUE(root);
  config::ValueReader r("skill.yaml", s.d);
  if (!parameter.empty())
    r.parameters()["period"] = {YAML::Load(parameter), {"skill.yaml", 9, 3}, "", false};
  read_skill_settings(r, (*root)["settings"], s.def);
  return s;
}

TEST(SkillSettings, ReadsTheThreeSettingsWithUnits) {
  const Settings s = read(
      "settings:\n  control_period: 2 ms\n  max_transitions_per_cycle: 4\n"
      "  bumpless_time: 80 ms\n");
  ASSERT_FALSE(s.d.has_errors()) << s.d.text();
  EXPECT_DOUBLE_EQ(s.def.control_period, 2e-3);
  EXPECT_EQ(s.def.max_transitions_per_cycle, 4);
  EXPECT_DOUBLE_EQ(s.def.bumpless_time, 0.08);
  const Settings none = read("settings: {}\n");
  EXPECT_DOUBLE_EQ(none.def.control_period, skill::SkillDefinition{}.control_period);
}

// The messages are the skill loader's own (tests/skill_files/bad/settings_out_of_range.yaml).
TEST(SkillSettings, MessagesAreTheSkillFilesAtEachNode) {
  const Settings s = read(
      "settings:\n  control_period: 1 s\n  max_transitions_per_cycle: 20\n  bumpless_time: -1 s\n"
      "  bumples_time: 1 s\n");
  const std::vector<std::string> want{
      "skill.yaml:5:3: error: settings: unknown key 'bumples_time'; did you mean 'bumpless_time'?",
      "skill.yaml:2:19: error: settings: 'control_period' = 1 s is out of range (0, 0.1] s",
      "skill.yaml:3:30: error: settings: 'max_transitions_per_cycle' = 20 is out of range [1, 16]",
      "skill.yaml:4:18: error: settings: 'bumpless_time' = -1 s is out of range [0, 10] s",
  };
  std::vector<std::string> got;
  for (const Diagnostic& x : s.d.all()) got.push_back(x.text());
  EXPECT_EQ(got, want);
  EXPECT_DOUBLE_EQ(s.def.control_period,
                   skill::SkillDefinition{}.control_period);  // left as it was
}

TEST(SkillSettings, ASettingMayBeASkillParameter) {
  const Settings ok = read("settings: {control_period: $period}\n", "4 ms");
  ASSERT_FALSE(ok.d.has_errors()) << ok.d.text();
  EXPECT_DOUBLE_EQ(ok.def.control_period, 4e-3);
  const Settings bad = read("settings: {control_period: $period}\n", "4 N");
  ASSERT_EQ(bad.d.all().size(), 1u);
  EXPECT_EQ(bad.d.all()[0].text(),
            "skill.yaml:1:28: error: settings: 'control_period': expected a time such as '50 ms', "
            "got a force ('4 N') (from parameter 'period' at line 9)");
}

TEST(SkillSettings, TheTableDescribesEachSetting) {
  const auto& t = skill_settings_fields();
  EXPECT_EQ(t[0].info.name, "control_period");
  EXPECT_EQ(t[0].info.quantity, Quantity::kTime);
  EXPECT_EQ(t[1].info.type, ParamType::kInteger);
  EXPECT_EQ(t[2].info.range.text(Quantity::kTime), "[0, 10] s");
}

}  // namespace
}  // namespace smp::skill
