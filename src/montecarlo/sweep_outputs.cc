#include "smp/montecarlo/sweep_outputs.h"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "smp/files/write_file.h"
#include "smp/montecarlo/shard_manifest.h"
#include "smp/montecarlo/sweep_sensitivity.h"
#include "smp/trace/json.h"

namespace smp::montecarlo {

std::string write_sweep_outputs(const SweepDefinition& sweep,
                                const std::vector<TrialResult>& results,
                                const SweepOutputOptions& options, const std::string& out) {
  namespace fs = std::filesystem;
  if (options.shard && options.snapshot == nullptr)
    throw std::invalid_argument("write_sweep_outputs: a shard's shard.json needs its snapshot");
  const fs::path folder(out);
  fs::create_directories(folder);
  files::write_file_atomically(
      (folder / "results.csv").string(),
      options.results_csv ? *options.results_csv : results_csv(sweep, results, options.world_path));
  files::write_file_atomically((folder / "summary.json").string(),
                               summary_json(sweep, results, options.timing, options.ursim_robot));
  if (options.shard) {
    const ShardManifest manifest = shard_manifest(sweep, *options.snapshot, options.world_path,
                                                  *options.shard, results, options.timing);
    files::write_file_atomically((folder / "shard.json").string(),
                                 json::text(manifest_json(manifest)));
  }
  if (options.skill == nullptr) return "";
  // The state machine with how many trials took each transition: where the skill fails.
  const report::TransitionCounts counts =
      options.transitions ? *options.transitions : transition_counts(results);
  const std::string states_dot = report::skill_dot(*options.skill, &counts);
  files::write_file_atomically((folder / "states.dot").string(), states_dot);
  return states_dot;
}

std::vector<std::string> write_sweep_figures(const SweepDefinition& sweep,
                                             const std::vector<TrialResult>& results,
                                             const std::string& states_dot,
                                             const std::string& out) {
  std::vector<std::string> warnings;
  if (results.empty()) return warnings;
  try {
    write_success_plots(sweep, results, out);
    write_sensitivity_plot(sweep, sweep_sensitivity(sweep, results), out);
  } catch (const std::exception& e) {
    warnings.push_back(fmt::format("no plots: {}", e.what()));
  }
  if (states_dot.empty()) return warnings;
  try {
    report::render_dot(states_dot, std::filesystem::path(out) / "states.png", "png");
  } catch (const report::GraphvizError& e) {
    warnings.push_back(fmt::format("no state graph: {}", e.what()));
  }
  return warnings;
}

}  // namespace smp::montecarlo
