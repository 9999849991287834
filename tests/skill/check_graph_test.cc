// Pass 3d: reachability (a warning) and ways out (an error) on a resolved definition.
#include <gtest/gtest.h>

#include "skill/passes.h"

namespace smp {
namespace {

skill::StateDef state(const std::string& name, int line, bool final = false) {
  skill::StateDef s;
  s.name = name;
  s.where = {"t.yaml", line, 3};
  s.final = final;
  return s;
}

TEST(CheckGraph, WarnsOfUnreachableStatesAndRefusesStatesWithoutAWayOut) {
  skill::SkillDefinition def;
  def.states = {state("seek", 1), state("stuck", 2), state("done", 3, true),
                state("orphan", 4, true)};
  def.states[0].transitions.push_back({0, Event::kContact, 1, {}, "edge.contact"});
  def.states[0].transitions.push_back({0, Event::kTimeout, 2, {}, "seek/timeout"});
  Diagnostics d;
  skill::check_graph(def, d);
  EXPECT_EQ(d.error_count(), 1);
  EXPECT_EQ(d.text(),
            "t.yaml:2:3: error: state 'stuck' is not final and has no way out: give it 'on', "
            "'timeout' or 'distance' transitions, or 'final'\n"
            "t.yaml:4:3: warning: state 'orphan' is unreachable from the initial state 'seek'\n");
}

TEST(CheckGraph, ReachesStatesThroughAnyPathFromTheInitialOne) {
  skill::SkillDefinition def;
  def.states = {state("a", 1), state("b", 2), state("c", 3, true)};
  def.initial = 1;  // b -> a -> c
  def.states[1].transitions.push_back({0, Event::kContact, 0, {}, "x.contact"});
  def.states[1].transitions.push_back({1, Event::kTimeout, 0, {}, "b/timeout"});
  def.states[0].transitions.push_back({0, Event::kContact, 2, {}, "x.contact"});
  def.states[0].transitions.push_back({2, Event::kTimeout, 2, {}, "a/timeout"});
  Diagnostics d;
  skill::check_graph(def, d);
  EXPECT_TRUE(d.all().empty()) << d.text();
}

// A state with a way out but no timeout waits forever if none of its events comes: a warning at
// the state (issue 16: a new user's skill hung in a state until the run's time limit).
TEST(CheckGraph, WarnsOfAStateWithNoTimeout) {
  skill::SkillDefinition def;
  def.states = {state("seek", 1), state("press", 2), state("done", 3, true)};
  def.states[0].transitions.push_back({0, Event::kContact, 1, {}, "edge.contact"});
  def.states[0].transitions.push_back({1, Event::kTimeout, 2, {}, "seek/timeout"});
  def.states[1].transitions.push_back({0, Event::kContactLost, 2, {}, "edge.contact_lost"});
  Diagnostics d;
  skill::check_graph(def, d);
  EXPECT_EQ(d.error_count(), 0);
  EXPECT_EQ(d.text(),
            "t.yaml:2:3: warning: state 'press' has no timeout: if none of its events comes, the "
            "skill waits in it until the run's time limit (give it 'timeout: {after: ..., to: "
            "...}')\n");
}

}  // namespace
}  // namespace smp
