// Pass 5: each instance built once; a constructor's ParamError at the parameter's place, the
// instance named by its role.
#include <gtest/gtest.h>

#include "skill/passes.h"
#include "smp/primitives/catalog.h"

namespace smp {
namespace {

// A low_pass whose cutoff is past its range: only the constructor's check sees it here.
skill::InstanceDef bad_low_pass(const std::string& name, skill::InstanceRole role) {
  skill::InstanceDef inst;
  inst.name = name;
  inst.info = find_primitive("low_pass");
  inst.where = {"t.yaml", 3, 3};
  inst.role = role;
  const auto& params = inst.info->params;
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].name == "cutoff") inst.values.emplace_back(i, ParamValue(1e9));
  }
  return inst;
}

TEST(TrialBuild, NamesASensingStageByItsRoleAtThePlaceOfItsParameter) {
  skill::SkillDefinition def;
  def.sensing.low_pass = true;
  def.sensing.low_pass_def = bad_low_pass("sensing.low_pass", skill::InstanceRole::kSensing);
  Diagnostics d;
  skill::trial_build(def, {{{"sensing.low_pass", "cutoff"}, {"t.yaml", 4, 13}}}, d);
  ASSERT_EQ(d.error_count(), 1) << d.text();
  EXPECT_EQ(d.all()[0].where.line, 4);
  EXPECT_EQ(d.all()[0].message.rfind("sensing 'low_pass': 'cutoff' ", 0), 0u) << d.text();
}

TEST(TrialBuild, NamesAnInstanceByItsRoleNotByItsName) {
  skill::SkillDefinition def;
  def.instances.push_back(
      bad_low_pass("sensing.looks_like_a_stage", skill::InstanceRole::kPrimitive));
  def.sensing.low_pass = true;
  def.sensing.low_pass_def = bad_low_pass("filter", skill::InstanceRole::kSensing);
  Diagnostics d;
  skill::trial_build(def, {}, d);  // no places: at the instances themselves
  ASSERT_EQ(d.error_count(), 2) << d.text();
  EXPECT_EQ(d.all()[0].where.line, 3);
  EXPECT_EQ(
      d.all()[0].message.rfind("primitive 'sensing.looks_like_a_stage' (low_pass): 'cutoff' ", 0),
      0u)
      << d.text();
  EXPECT_EQ(d.all()[1].message.rfind("sensing 'low_pass': 'cutoff' ", 0), 0u) << d.text();
}

TEST(TrialBuild, ADefinitionThatBuildsGivesNoMessage) {
  skill::SkillDefinition def;
  skill::InstanceDef v;
  v.name = "v";
  v.info = find_primitive("velocity");
  def.instances.push_back(v);
  Diagnostics d;
  skill::trial_build(def, {}, d);
  EXPECT_TRUE(d.all().empty()) << d.text();
}

}  // namespace
}  // namespace smp
