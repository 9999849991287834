#pragma once
// `smp graph SKILL [--set name=value] [--format svg|png|dot] [--out FILE]`: the skill's state
// machine as a picture through Graphviz (report/skill_graph.h): states with what they run,
// transitions by their events, timeouts and distances as such, final states marked success or
// failure. Exit 0; 2 for a bad skill file, --set or format; 1 when Graphviz is missing or fails.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace smp::cli {

struct GraphArgs {
  std::string skill;
  std::vector<std::string> sets;
  std::string format = "svg";
  std::string out;  // empty: <skill name>_states.<format> in the current folder
};

CLI::App* add_graph(CLI::App& app, GraphArgs& args);
int graph(const GraphArgs& args);

}  // namespace smp::cli
