#include "graph.h"

#include <fmt/format.h>

#include "cli_support.h"
#include "smp/files/write_file.h"
#include "smp/report/skill_graph.h"
#include "smp/skill/loader.h"
#include "smp/skill/overrides.h"

namespace smp::cli {

CLI::App* add_graph(CLI::App& app, GraphArgs& a) {
  CLI::App* g = app.add_subcommand(
      "graph", "draw a skill's state machine: states, transitions by event (Graphviz)");
  g->add_option("skill", a.skill, "skill file")->required();
  g->add_option("--set", a.sets, "override a skill parameter: name=value");
  g->add_option("--format", a.format, "svg, png or dot (the Graphviz text)")
      ->check(CLI::IsMember({"svg", "png", "dot"}));
  g->add_option("--out", a.out, "the file (default: <skill name>_states.<format>)");
  return g;
}

int graph(const GraphArgs& a) {
  const auto sets = parse_sets("graph", a.sets);
  if (!sets) return kExitBadInput;
  const skill::SkillLoad load =
      skill::load_skill_file(a.skill, skill::split_overrides(*sets).skill);
  if (print_diagnostics(load.diagnostics)) return kExitBadInput;
  const std::string out =
      a.out.empty() ? fmt::format("{}_states.{}", load.skill->name, a.format) : a.out;
  const std::string dot = report::skill_dot(*load.skill);
  try {
    if (a.format == "dot")
      files::write_file_atomically(out, dot);
    else
      report::render_dot(dot, out, a.format);
  } catch (const report::GraphvizError& e) {
    print_error("graph", e.what());
    return kExitFailure;
  }
  fmt::print("{}\n", out);
  return kExitSuccess;
}

}  // namespace smp::cli
