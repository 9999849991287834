#include "replay.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>

#include "cli_support.h"
#include "smp/sim/world_file.h"
#include "smp/skill/loader.h"
#include "smp/trace/replay.h"
#include "smp/trace/trace_header.h"
#ifdef SMP_WITH_UR
#include "smp/ur/robot_file.h"
#endif
#include "smp/trace/trace_stream.h"

namespace smp::cli {
namespace {

namespace fs = std::filesystem;

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

void print_transitions(const char* title, const std::vector<TraceTransition>& ts) {
  fmt::print("  {}:\n", title);
  for (const TraceTransition& t : ts) {
    if (t.from.empty())
      fmt::print("    {:8.3f} s  start in '{}'\n", t.t, t.to);
    else
      fmt::print("    {:8.3f} s  {} -> {} ({})\n", t.t, t.from, t.to, t.events);
  }
}

bool same_transitions(const std::vector<TraceTransition>& a,
                      const std::vector<TraceTransition>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].row != b[i].row || a[i].to != b[i].to || a[i].events != b[i].events) return false;
  }
  return true;
}

}  // namespace

CLI::App* add_replay(CLI::App& app, ReplayArgs& a) {
  CLI::App* c = app.add_subcommand(
      "replay", "run a skill again on a trace's recorded sensing and compare, cycle by cycle");
  c->add_option("trace", a.trace, "trace.csv of a run")->required();
  c->add_option("skill", a.skill, "skill file (default: the one stored in the trace)");
  c->add_option("--set", a.sets,
                "skill parameter or supervisor limit: name=value (after the trace's)");
  c->add_option("--out", a.out, "the replay's trace (default: replay.csv beside TRACE)");
  c->add_flag("--quiet", a.quiet, "print only the verdict");
  return c;
}

int replay(const ReplayArgs& a) {
  // The header only: the rows are streamed by the replay (any length, bounded memory).
  std::vector<std::string> recorded_header;
  try {
    recorded_header = TraceStream(a.trace, TraceRows::kAll).header();
  } catch (const std::exception& e) {
    print_error("replay", e.what());
    return 2;
  }
  std::vector<std::string> sets = header_values(recorded_header, "set");
  sets.insert(sets.end(), a.sets.begin(), a.sets.end());
  const auto parsed = parse_sets("replay", sets);
  if (!parsed) return 2;
  const skill::SplitOverrides split = skill::split_overrides(*parsed);

  const std::vector<std::string> skill_lines = header_values(recorded_header, "skill-file");
  if (a.skill.empty() && skill_lines.empty()) {
    print_error("replay", fmt::format("{} stores no skill file: name the skill", a.trace));
    return 2;
  }
  const std::string skill_name =
      a.skill.empty() ? fmt::format("{} (skill-file)", a.trace) : a.skill;
  skill::SkillLoad skill =
      a.skill.empty() ? skill::load_skill_text(joined(skill_lines), skill_name, split.skill)
                      : skill::load_skill_file(a.skill, split.skill);
  if (print_diagnostics(skill.diagnostics)) return 2;

  // The supervisor's limits: the world file's of a run in the cell, the robot file's of a run
  // on a robot (whose controller's period the skill ran at).
  SupervisorLimits limits;
  const std::vector<std::string> world_lines = header_values(recorded_header, "world-file");
  const std::vector<std::string> robot_lines = header_values(recorded_header, "robot-file");
  if (!world_lines.empty()) {
    const sim::WorldLoad world = sim::load_world_text(
        joined(world_lines), fmt::format("{} (world-file)", a.trace), split.world);
    if (print_diagnostics(world.diagnostics)) return 2;
    limits = world.world->supervisor;
  } else if (!robot_lines.empty()) {
#ifdef SMP_WITH_UR
    const ur::RobotLoad robot =
        ur::load_robot_text(joined(robot_lines), fmt::format("{} (robot-file)", a.trace));
    if (print_diagnostics(robot.diagnostics)) return 2;
    limits = robot.robot->supervisor;
#else
    print_error("replay", fmt::format("{} is of a run on a UR arm: this smp is built without "
                                      "the UR driver (scripts/setup_ur_client_library.sh)",
                                      a.trace));
    return 2;
#endif
    if (!split.world.empty()) {
      print_error("replay", fmt::format("--set {}: a run on a robot has no world file",
                                        split.world.front().name));
      return 2;
    }
  } else {
    print_error("replay",
                fmt::format("{} stores no world or robot file (the supervisor's limits)", a.trace));
    return 2;
  }
  if (const auto period = header_values(recorded_header, "control-period"); !period.empty()) {
    double dt = 0.0;  // s
    const std::string& text = period.front();
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), dt);
    if (ec != std::errc() || end != text.data() + text.size() || !(dt > 0.0) || dt > 1.0) {
      print_error("replay", fmt::format("{}: 'control-period: {}' is not a period in seconds",
                                        a.trace, text));
      return 2;
    }
    skill.skill->control_period = dt;
  }

  const std::string out =
      a.out.empty() ? (fs::path(a.trace).parent_path() / "replay.csv").string() : a.out;
  std::vector<std::string> header = trace_preamble();
  header.push_back("replay-of: " + a.trace);
  header.push_back("skill: " + skill_name);
  for (const std::string& s : sets) header.push_back("set: " + s);
  ReplayReport r;
  try {
    r = replay_trace_file(a.trace, std::move(*skill.skill), limits, out, header);
  } catch (const std::exception& e) {
    print_error("replay", e.what());
    return 2;
  }

  if (r.recorded_last_row_cut)
    print_warning("replay", fmt::format("{}: the last row is cut (the run was killed while "
                                        "writing it) and is left out",
                                        a.trace));
  if (!a.quiet) {
    fmt::print("replay of {} with {}: {} cycles recorded, {} replayed; replay trace {}\n", a.trace,
               skill_name, r.recorded_rows, r.replayed_rows, out);
    fmt::print("  compared {} columns", r.compared.size());
    if (!r.not_compared.empty()) {
      std::string list;
      for (const std::string& c : r.not_compared) list += (list.empty() ? "" : ", ") + c;
      fmt::print("; not replayed: {}", list);
    }
    fmt::print("\n");
    if (!r.replay_only.empty()) {
      std::string list;
      for (const std::string& c : r.replay_only) list += (list.empty() ? "" : ", ") + c;
      fmt::print("  columns the recording does not have: {}\n", list);
    }
    const bool same = same_transitions(r.recorded_transitions, r.replayed_transitions);
    print_transitions(same ? "transitions (recorded and replayed)" : "recorded transitions",
                      r.recorded_transitions);
    if (!same) print_transitions("replayed transitions", r.replayed_transitions);
  }
  if (r.identical()) {
    fmt::print(
        "identical: all {} cycles match bit for bit (states, events, supervisor, commands, "
        "wrench, sensing outputs)\n",
        r.recorded_rows);
    return 0;
  }
  if (r.first) {
    const auto at = [](const ReplayDifference& d) {
      return fmt::format(
          "row {} ({})", d.row + 1,
          std::isnan(d.t) ? std::string("settling") : fmt::format("t {:.3f} s", d.t));
    };
    const ReplayDifference& d = *r.first;
    fmt::print(
        "differs: first at {}, column {}: recorded '{}', replayed '{}'; {} of {} cycles "
        "differ\n",
        at(d), d.column, d.recorded, d.replayed, r.differing_rows,
        std::min(r.recorded_rows, r.replayed_rows));
    if (r.first_command) {
      fmt::print(
          "  the command written to the robot first differs at {} ({}): from there on the "
          "recorded sensing no longer answers the replayed commands\n",
          at(*r.first_command), r.first_command->column);
    } else {
      fmt::print("  the commands written to the robot are the same in every compared cycle\n");
    }
  }
  if (r.recorded_rows != r.replayed_rows) {
    fmt::print("differs: the recording has {} cycles, the replay {} (it ended '{}')\n",
               r.recorded_rows, r.replayed_rows, r.replayed_final_phase);
  }
  return 1;
}

}  // namespace smp::cli
