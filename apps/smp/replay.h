#pragma once
// `smp replay TRACE [SKILL] [--set name=value]... [--out FILE] [--quiet]`: runs the skill's
// cycle again on the sensing a run recorded (trace/replay.h), without the simulator, and says
// whether every cycle's state, events, supervisor status, commands, conditioned wrench and
// sensing outputs match the recorded run bit for bit. The skill is SKILL or, by default, the
// skill file stored in the trace's header; the trace's own --set values apply first, then
// these (`--set goal_threshold=0.9` retunes a threshold offline). The supervisor's limits come
// from the world file in the header (a dotted --set changes them: supervisor.max_force=5N).
// The replay's trace goes to FILE (default: replay.csv beside TRACE). Exit 0 when the replay
// matches, 1 when it differs, 2 for bad input.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace smp::cli {

struct ReplayArgs {
  std::string trace;
  std::string skill;  // empty: the skill file in the trace's header
  std::vector<std::string> sets;
  std::string out;    // empty: replay.csv beside the trace
  bool quiet = false;
};

CLI::App* add_replay(CLI::App& app, ReplayArgs& args);
int replay(const ReplayArgs& args);

}  // namespace smp::cli
