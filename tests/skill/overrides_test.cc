#include "smp/skill/overrides.h"

#include <gtest/gtest.h>

namespace smp {
namespace {

TEST(Overrides, ADottedNameIsAWorldFieldAnyOtherASkillParameter) {
  const skill::SplitOverrides s = skill::split_overrides({{"goal_threshold", "0.9"},
                                                          {"start.position_error.x", "1 mm"},
                                                          {"goal_detection", "false"},
                                                          {"supervisor.max_force", "5 N"}});
  ASSERT_EQ(s.skill.size(), 2u);
  EXPECT_EQ(s.skill[0].name, "goal_threshold");
  EXPECT_EQ(s.skill[0].value, "0.9");
  EXPECT_EQ(s.skill[1].name, "goal_detection");
  ASSERT_EQ(s.world.size(), 2u);
  EXPECT_EQ(s.world[0].name, "start.position_error.x");
  EXPECT_EQ(s.world[0].value, "1 mm");
  EXPECT_EQ(s.world[1].name, "supervisor.max_force");
  EXPECT_TRUE(skill::names_world_field("a.b"));
  EXPECT_FALSE(skill::names_world_field("ab"));
}

TEST(Overrides, ParsesEveryTextOrNamesTheOneWithoutAnEqualsSign) {
  const auto parsed = skill::parse_overrides({"a=1", "start.position_error=[0, 1 mm, 0]"});
  ASSERT_TRUE(parsed);
  ASSERT_EQ(parsed->size(), 2u);
  EXPECT_EQ((*parsed)[1].name, "start.position_error");
  EXPECT_EQ((*parsed)[1].value, "[0, 1 mm, 0]");
  std::string bad;
  EXPECT_FALSE(skill::parse_overrides({"a=1", "goal_threshold", "b=2"}, &bad));
  EXPECT_EQ(bad, "goal_threshold");
  EXPECT_FALSE(skill::parse_overrides({"=1"}, &bad));
  EXPECT_EQ(bad, "=1");
}

}  // namespace
}  // namespace smp
