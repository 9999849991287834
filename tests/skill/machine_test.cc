#include "smp/skill/machine.h"

#include <gtest/gtest.h>

#include "smp/skill/loader.h"
#include "support/alloc_counter.h"
#include "support/scripted_cell.h"

namespace smp {
namespace {

skill::SkillDefinition load(const std::string& relative,
                            const std::vector<skill::Override>& o = {}) {
  skill::SkillLoad r = skill::load_skill_file(std::string(SMP_SOURCE_DIR) + "/" + relative, o);
  if (!r.skill) throw std::runtime_error(r.diagnostics.text());
  return std::move(*r.skill);
}

using test::ScriptedCell;

struct Walk {
  std::vector<std::string> states;
  std::vector<std::string> events;
  bool succeeded = false;
  double t = 0;
};

Walk run(skill::SkillMachine& m, ScriptedCell& cell, int max_cycles) {
  Signals& bus = m.bus();
  m.start();
  for (int k = 0; k < max_cycles && !m.finished(); ++k) {
    bus.cycle = k;
    bus.t = k * bus.dt;
    bus.task_T_tool.position = cell.p;
    bus.wrench = cell.force();
    m.step();
    cell.move(m.reference(), bus.dt);
  }
  Walk w;
  const skill::SkillDefinition& d = m.definition();
  w.states.push_back(d.states[d.initial].name);
  for (const skill::TransitionRecord& r : m.transitions()) {
    w.states.push_back(d.states[r.to].name);
    w.events.push_back(d.instances[r.instance].name + "." + std::string(event_name(r.event)));
  }
  w.succeeded = m.succeeded();
  w.t = bus.t;
  return w;
}

TEST(SkillMachine, WalksThePapersDConnectorStatesOnScriptedSensing) {
  skill::SkillMachine m(load("tests/skill_files/good/dconnector_scripted.yaml"));
  ScriptedCell cell;
  const Walk w = run(m, cell, 60000);
  EXPECT_EQ(w.states, (std::vector<std::string>{"find_edge", "lift_clear", "insert", "mated"}));
  EXPECT_EQ(w.events, (std::vector<std::string>{"edge.contact", "edge.contact_lost", "mated.goal"}));
  EXPECT_TRUE(w.succeeded);
  EXPECT_TRUE(cell.inside);
  EXPECT_EQ(m.reference().vector.norm(), 0.0);  // a final state commands no motion
}

TEST(SkillMachine, WithoutGoalDetectionTheMotionGoesOnUntilTheTimeout) {
  skill::SkillMachine m(
      load("tests/skill_files/good/dconnector_scripted.yaml", {{"goal_detection", "false"}}));
  ScriptedCell cell;
  const Walk w = run(m, cell, 60000);
  EXPECT_EQ(w.states, (std::vector<std::string>{"find_edge", "lift_clear", "insert", "timed_out"}));
  EXPECT_FALSE(w.succeeded);
}

TEST(SkillMachine, AnInstanceInTwoConsecutiveStatesKeepsItsInnerState) {
  // The guarded move 'edge' runs in find_edge and lift_clear: it must still be maintaining
  // contact (not seeking again) after the transition, as in the paper.
  skill::SkillMachine m(load("tests/skill_files/good/dconnector_scripted.yaml"));
  ScriptedCell cell;
  Signals& bus = m.bus();
  m.start();
  std::size_t edge = 0;
  for (std::size_t i = 0; i < m.definition().instances.size(); ++i) {
    if (m.definition().instances[i].name == "edge") edge = i;
  }
  for (int k = 0; k < 20000 && m.definition().states[m.state()].name != "lift_clear"; ++k) {
    bus.t = k * bus.dt;
    bus.task_T_tool.position = cell.p;
    bus.wrench = cell.force();
    m.step();
    cell.move(m.reference(), bus.dt);
  }
  ASSERT_EQ(m.definition().states[m.state()].name, "lift_clear");
  bus.t += bus.dt;
  m.step();
  EXPECT_EQ(m.instance(edge).output().sensing[0], 1.0);  // phase: maintaining
}

TEST(SkillMachine, AccommodationSwitchIsBumpless) {
  const std::string text = R"(skill: switch
settings: {bumpless_time: 50 ms}
primitives:
  soft: {type: accommodation, matrix: {linear: [2 mm/s/N, 2 mm/s/N, 2 mm/s/N], angular: [0, 0, 0]}}
  stiff: {type: accommodation, matrix: {linear: [0.5 mm/s/N, 0.5 mm/s/N, 0.5 mm/s/N], angular: [0, 0, 0]}}
states:
  a: {run: [soft], timeout: {after: 100 ms, to: b}}
  b: {run: [stiff], timeout: {after: 1 s, to: end}}
  end: {final: success, reason: done}
initial: a
)";
  skill::SkillLoad r = skill::load_skill_text(text, "switch.yaml");
  ASSERT_TRUE(r.skill) << r.diagnostics.text();
  skill::SkillMachine m(std::move(*r.skill));
  m.bus().wrench = Wrench(Vec3(0, 0, 4), Vec3::Zero());  // a steady 4 N push
  m.start();
  double previous = 0, biggest_jump = 0;
  std::vector<double> vz;
  for (int k = 0; k < 400; ++k) {
    m.bus().t = k * m.bus().dt;
    m.step();
    const double v = m.reference().linear().z();
    if (k > 0) biggest_jump = std::max(biggest_jump, std::abs(v - previous));
    previous = v;
    vz.push_back(v);
  }
  EXPECT_NEAR(vz[50], 8e-3, 1e-12);  // soft: 2 mm/s/N * 4 N
  // From the cycle after the switch, stiff (0.5 mm/s/N * 4 N) plus the 6 mm/s difference
  // decaying by exp(-dt / 50 ms) per cycle.
  ASSERT_FALSE(m.transitions().empty());
  const int switched = static_cast<int>(std::lround(m.transitions()[0].t / m.bus().dt));
  const double decay = std::exp(-1e-3 / 0.05);
  EXPECT_NEAR(vz[switched + 1], 8e-3, 1e-12);
  EXPECT_NEAR(vz[399], 2e-3 + 6e-3 * std::pow(decay, 399 - switched - 1), 1e-12);
  // Without the blend v_ref would step by 6 mm/s; with it no cycle changes it by more than the
  // first-order decay allows: 6 mm/s * (1 - exp(-1 ms / 50 ms)) = 0.119 mm/s.
  EXPECT_LT(biggest_jump, 6e-3 * (1 - std::exp(-1e-3 / 0.05)) + 1e-12);
}

// Three states whose exit is already true on entry (a 5 N push against 1 N limits): one
// transition per cycle by default, all of them in one cycle when the file allows it.
int cycles_to_finish(int max_transitions) {
  const std::string text = "skill: chain\nsettings: {max_transitions_per_cycle: " + std::to_string(max_transitions) +
                           R"(}
primitives:
  f1: {type: force_limit, limit: 1 N}
  f2: {type: force_limit, limit: 1 N}
  f3: {type: force_limit, limit: 1 N}
states:
  a: {run: [f1], on: {f1.limit: b}}
  b: {run: [f2], on: {f2.limit: c}}
  c: {run: [f3], on: {f3.limit: end}}
  end: {final: success, reason: done}
initial: a
)";
  skill::SkillLoad r = skill::load_skill_text(text, "chain.yaml");
  if (!r.skill) throw std::runtime_error(r.diagnostics.text());
  skill::SkillMachine m(std::move(*r.skill));
  m.bus().wrench = Wrench(Vec3(0, 0, 5), Vec3::Zero());
  m.start();
  int k = 0;
  while (!m.finished() && k < 100) m.step(), ++k;
  EXPECT_EQ(m.transitions().size(), 3u);
  return k;
}

TEST(SkillMachine, AtMostOneTransitionPerCycleUnlessTheFileSaysOtherwise) {
  EXPECT_EQ(cycles_to_finish(1), 3);
  EXPECT_EQ(cycles_to_finish(3), 1);
  EXPECT_EQ(cycles_to_finish(2), 2);
}

TEST(SkillMachine, AWholeSkillRunAllocatesNothingInTheCycle) {
  skill::SkillMachine m(load("tests/skill_files/good/dconnector_scripted.yaml"));
  ScriptedCell cell;
  Signals& bus = m.bus();
  m.start();
  test::AllocationScope scope;
  int k = 0;
  for (; k < 60000 && !m.finished(); ++k) {
    bus.cycle = k;
    bus.t = k * bus.dt;
    bus.task_T_tool.position = cell.p;
    bus.wrench = cell.force();
    m.step();
    cell.move(m.reference(), bus.dt);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_TRUE(m.succeeded());
  EXPECT_GT(k, 1000);
}

}  // namespace
}  // namespace smp
