#pragma once
// A sweep's output folder (docs/sweeps.md, docs/scale-out.md), as `smp sweep` and `smp sweep
// merge` write it: results.csv, summary.json, states.dot (the skill's machine with how many
// trials took each transition) and, for a shard, shard.json; then the figures,
// success_vs_<parameter>.png, sensitivity.png and states.png. Reporting code.
#include <optional>
#include <string>
#include <vector>

#include "smp/files/file_snapshot.h"
#include "smp/montecarlo/sweep_file.h"
#include "smp/montecarlo/sweep_report.h"
#include "smp/montecarlo/trial_shard.h"
#include "smp/report/skill_graph.h"
#include "smp/skill/definition.h"

namespace smp::montecarlo {

// What the outputs are written from, beside the sweep and its results.
struct SweepOutputOptions {
  SweepTiming timing;      // summary.json's (and shard.json's) jobs and wall time
  std::string world_path;  // the world file trial 0 read: the rerun column's, shard.json's
  const skill::SkillDefinition* skill = nullptr;  // trial 0's machine, for states.dot; null: none
  std::optional<report::TransitionCounts>
      transitions;                              // states.dot's counts; none: over the results
  std::optional<std::string> results_csv;       // a merge's rows; none: results_csv(sweep, results)
  std::optional<TrialShard> shard;              // a shard's run: shard.json too (shard_manifest.h)
  // The texts the sweep read when it started: shard.json's digests are theirs. Needed by a shard.
  const files::FileSnapshot* snapshot = nullptr;
  std::string ursim_robot;  // the robot file of trials run over UR's protocols; empty: in the cell
};

// Writes results.csv, summary.json, states.dot (with a skill) and, for a shard, shard.json into
// the folder `out` (created), each file whole or not at all. Returns states.dot's text ("" when
// none was written), for write_sweep_figures.
// @throw files::WriteError, std::filesystem::filesystem_error for the folder,
// std::invalid_argument for a shard without its snapshot.
std::string write_sweep_outputs(const SweepDefinition& sweep,
                                const std::vector<TrialResult>& results,
                                const SweepOutputOptions& options, const std::string& out);

// success_vs_<parameter>.png for every parameter that is not fixed (sweep_report.h), then
// states.png from `states_dot` (none when it is ""), into `out`; nothing without results. A
// figure that cannot be drawn (gnuplot or Graphviz missing or failing) is not an error: returns
// why, one message each ("no plots: ...", "no state graph: ..."). With the success plots,
// sensitivity.png (sweep_sensitivity.h).
std::vector<std::string> write_sweep_figures(const SweepDefinition& sweep,
                                             const std::vector<TrialResult>& results,
                                             const std::string& states_dot, const std::string& out);

}  // namespace smp::montecarlo
