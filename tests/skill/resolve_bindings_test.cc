// Pass 4: ports that read another instance, resolved and checked against the run lists.
#include "pass_fixture.h"

namespace smp {
namespace {

const std::string kPrimitives = R"(skill: s
primitives:
  edge: {type: guarded_move, direction: [0, 1, 0]}
  wiggle: {type: dither, linear_amplitude: [4 mm/s, 0, 0], frequency: 0.7 Hz}
)";

TEST_F(PassTest, ResolveBindingsPointsAPortAtItsInstance) {
  const auto schema =
      parse_and_read_instances(kPrimitives + R"(  mated: {type: correlation, command: wiggle}
states:
  insert: {run: [wiggle, mated], on: {mated.goal: done}}
  done: {final: success, reason: mated}
initial: insert
)");
  skill::resolve_states(schema, c_, def_);
  skill::resolve_bindings(schema, c_, def_);
  EXPECT_TRUE(messages().empty()) << d_.text();
  EXPECT_EQ(def_.instances[2].bindings, (std::vector<std::size_t>{1}));
  EXPECT_TRUE(def_.instances[0].bindings.empty());
}

TEST_F(PassTest, ResolveBindingsReportsMissingUndefinedMistypedAndIdleInstances) {
  const auto schema = parse_and_read_instances(kPrimitives + R"(  a: {type: correlation}
  b: {type: correlation, command: wigle}
  c: {type: correlation, command: edge}
  d: {type: hole_centering, dither: wiggle}
states:
  insert: {run: [edge, d], on: {edge.contact: done}}
  done: {final: success, reason: mated}
initial: insert
)");
  skill::resolve_states(schema, c_, def_);
  EXPECT_TRUE(messages().empty()) << d_.text();  // bindings are not the states' business
  skill::resolve_bindings(schema, c_, def_);
  EXPECT_EQ(
      messages(),
      (std::vector<std::string>{
          "t.yaml:5:3: error: primitive 'a' (correlation): missing required key 'command' (the "
          "dither instance it reads)",
          "t.yaml:6:35: error: primitive 'b' (correlation): 'command': undefined primitive "
          "'wigle'; "
          "did you mean 'wiggle'?",
          "t.yaml:7:35: error: primitive 'c' (correlation): 'command': 'edge' is a guarded_move; "
          "expected a dither",
          "t.yaml:10:3: error: state 'insert': primitive 'd' reads 'wiggle', which does not run in "
          "this state",
      }));
}

}  // namespace
}  // namespace smp
