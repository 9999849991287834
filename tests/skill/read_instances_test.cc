// Pass 3b: types and parameter values of every instance, the sensing chain's stages in place.
#include "pass_fixture.h"

namespace smp {
namespace {

double real_param(const skill::InstanceDef& inst, const std::string& name) {
  for (const auto& [index, value] : inst.values) {
    if (inst.info->params[index].name == name) return std::get<double>(value);
  }
  throw std::runtime_error("no parameter " + name);
}

TEST_F(PassTest, ReadInstancesGivesTypesSiValuesRolesAndPlaces) {
  parse_and_read_instances(R"(skill: s
parameters: {speed: 5 mm/s}
sensing:
  low_pass: {cutoff: 50 Hz}
primitives:
  edge: {type: guarded_move, direction: [0, 1, 0], speed: $speed}
states:
  seek: {run: [edge], timeout: {after: 2 min, to: done}}
  done: {final: success, reason: found}
initial: seek
)");
  EXPECT_TRUE(messages().empty()) << d_.text();
  ASSERT_EQ(def_.instances.size(), 2u);
  const skill::InstanceDef& edge = def_.instances[0];
  EXPECT_EQ(edge.info->type, "guarded_move");
  EXPECT_EQ(edge.role, skill::InstanceRole::kPrimitive);
  EXPECT_DOUBLE_EQ(real_param(edge, "speed"), 5e-3);  // m/s, through the parameter
  EXPECT_EQ(edge.where.line, 6);
  const skill::InstanceDef& timeout = def_.instances[1];
  EXPECT_EQ(timeout.name, "seek/timeout");
  EXPECT_EQ(timeout.role, skill::InstanceRole::kHidden);
  EXPECT_DOUBLE_EQ(real_param(timeout, "duration"), 120.0);  // s
  EXPECT_EQ(timeout.where.line, 8);                          // at its `timeout:`
  // The stage goes to its place in the chain, known to be sensing by its role.
  EXPECT_TRUE(def_.sensing.low_pass);
  EXPECT_FALSE(def_.sensing.tare || def_.sensing.gravity);
  EXPECT_EQ(def_.sensing.low_pass_def.role, skill::InstanceRole::kSensing);
  EXPECT_DOUBLE_EQ(real_param(def_.sensing.low_pass_def, "cutoff"), 50.0);
  // Places of what the file wrote, for the trial build's messages; none for the sugar.
  EXPECT_EQ(places_.at({"edge", "speed"}).line, 6);
  EXPECT_EQ(places_.at({"sensing.low_pass", "cutoff"}).line, 4);
  EXPECT_FALSE(places_.contains({"seek/timeout", "duration"}));
}

TEST_F(PassTest, ReadInstancesReportsTypesFirstThenValuesInTheFilesWords) {
  parse_and_read_instances(R"(skill: s
primitives:
  edge: {type: guarded_move, direction: [0, 1, 0], sped: 5 mm/s}
  filter: {type: low_pass}
  push: {type: guarded_mov}
states:
  seek: {run: [edge], timeout: {after: 5 N, to: done}}
  done: {final: success, reason: found}
initial: seek
)");
  EXPECT_EQ(
      messages(),
      (std::vector<std::string>{
          "t.yaml:4:18: error: primitive 'filter': 'low_pass' belongs in the skill's 'sensing' "
          "section, not among the primitives",
          "t.yaml:5:16: error: primitive 'push': unknown primitive type 'guarded_mov'; did you "
          "mean "
          "'guarded_move'?",
          "t.yaml:3:52: error: primitive 'edge' (guarded_move): unknown parameter 'sped'; did you "
          "mean 'speed'?",
          "t.yaml:7:40: error: state 'seek': 'timeout': 'after': expected a time such as '50 ms', "
          "got "
          "a force ('5 N')",
      }));
  // The instances whose type failed are not instances: the rest keep their order.
  ASSERT_EQ(def_.instances.size(), 2u);
  EXPECT_EQ(def_.instances[0].name, "edge");
  EXPECT_EQ(def_.instances[1].name, "seek/timeout");
}

}  // namespace
}  // namespace smp
