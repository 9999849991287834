// The state graph: every state and transition of the skill, labelled by its event (a state's
// timeout and distance as such), final states marked, a sweep's counts on the edges; and dot
// draws it.
#include "smp/report/skill_graph.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "smp/skill/loader.h"

namespace smp {
namespace {

skill::SkillDefinition load(const std::string& text) {
  skill::SkillLoad r = skill::load_skill_text(text, "graph.yaml");
  EXPECT_TRUE(r.skill) << r.diagnostics.text();
  return std::move(*r.skill);
}

// tests/skill_files/good/minimal.yaml with a distance on its insert state.
const char* kSkill = R"(skill: minimal
parameters:
  speed: 5 mm/s
primitives:
  edge:
    type: guarded_move
    direction: [0, 1, 0]
    speed: $speed
  wiggle:
    type: dither
    linear_amplitude: [4 mm/s, 0, 0]
    frequency: 0.7 Hz
  mated:
    type: correlation
    command: wiggle
states:
  seek:
    run: [edge]
    on:
      edge.contact: insert
    timeout: {after: 5 s, to: failed}
  insert:
    run: [wiggle, mated]
    on:
      mated.goal: done
    distance: {beyond: 4.5 mm, direction: [0, 0, -1], frame: task, to: done}
    timeout: {after: 12 s, to: failed}
  done: {final: success, reason: mated}
  failed: {final: failure, reason: timed out}
initial: seek
)";

TEST(SkillGraph, EveryStateAndTransitionByItsEvent) {
  const std::string dot = report::skill_dot(load(kSkill));
  EXPECT_NE(dot.find("start -> \"seek\";"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"seek\" [shape=box, style=rounded, label=\"seek\\n[edge]\"]"),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("\"insert\" [shape=box, style=rounded, label=\"insert\\n[wiggle, mated]\"]"),
            std::string::npos)
      << "the hidden timeout and distance are not listed as runs:\n" << dot;
  EXPECT_NE(dot.find("\"seek\" -> \"insert\" [label=\"edge.contact\"];"), std::string::npos);
  EXPECT_NE(dot.find("\"seek\" -> \"failed\" [label=\"after 5 s\"];"), std::string::npos);
  EXPECT_NE(dot.find("\"insert\" -> \"done\" [label=\"mated.goal\"];"), std::string::npos);
  EXPECT_NE(dot.find("\"insert\" -> \"done\" [label=\"4.5 mm down\"];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"insert\" -> \"failed\" [label=\"after 12 s\"];"), std::string::npos);
  EXPECT_NE(dot.find("\"done\" [shape=box, style=\"rounded,filled\", peripheries=2, "
                     "fillcolor=\"#c7e9c0\", label=\"done\\nsuccess\"]"),
            std::string::npos);
  EXPECT_NE(dot.find("fillcolor=\"#fcbba1\", label=\"failed\\nfailure\""), std::string::npos);
  EXPECT_EQ(dot.find("of"), std::string::npos) << "no counts without a sweep";
}

TEST(SkillGraph, ASweepsCountsOnEveryEdgeAndTheUntakenOnesGrey) {
  report::TransitionCounts c;
  c.trials = 4;
  c.taken[{"seek", "insert", "edge.contact"}] = 4;
  c.taken[{"insert", "done", "mated.goal"}] = 3;
  c.taken[{"insert", "failed", "insert/timeout.timeout"}] = 1;
  const std::string dot = report::skill_dot(load(kSkill), &c);
  EXPECT_NE(dot.find("label=\"minimal: transitions taken in 4 trials\""), std::string::npos);
  EXPECT_NE(dot.find("\"seek\" -> \"insert\" [label=\"edge.contact\\n4 of 4\", penwidth=5.00];"),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("\"insert\" -> \"failed\" [label=\"after 12 s\\n1 of 4\", penwidth=3.00];"),
            std::string::npos)
      << "a timeout's count by its hidden instance's event:\n" << dot;
  EXPECT_NE(dot.find("\"seek\" -> \"failed\" [label=\"after 5 s\\n0 of 4\", style=dashed"),
            std::string::npos);
  EXPECT_NE(dot.find("\"insert\" -> \"done\" [label=\"4.5 mm down\\n0 of 4\", style=dashed"),
            std::string::npos);
}

TEST(SkillGraph, DotDrawsItAsSvg) {
  const auto out = std::filesystem::path(::testing::TempDir()) / "minimal_states.svg";
  std::filesystem::remove(out);
  try {
    report::render_dot(report::skill_dot(load(kSkill)), out, "svg");
  } catch (const report::GraphvizError& e) {
    GTEST_SKIP() << e.what();  // no Graphviz on this machine: scripts/setup.sh installs it
  }
  std::string svg;
  std::getline(std::ifstream(out), svg, '\0');
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  for (const char* state : {"seek", "insert", "done", "failed"})
    EXPECT_NE(svg.find(std::string(">") + state + "</text>"), std::string::npos) << state;
  EXPECT_THROW(report::render_dot("digraph {", out, "svg"), report::GraphvizError)
      << "dot's own error";
}

}  // namespace
}  // namespace smp
