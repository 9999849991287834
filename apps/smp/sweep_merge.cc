#include "sweep_merge.h"

#include <fmt/format.h>

#include "cli_support.h"
#include "smp/montecarlo/statistics.h"
#include "smp/montecarlo/sweep_merge.h"
#include "smp/montecarlo/sweep_outputs.h"
#include "smp/montecarlo/sweep_sensitivity.h"
#include "smp/montecarlo/trial_runner.h"

namespace smp::cli {
namespace {

constexpr const char* kCommand = "sweep merge";

}  // namespace

CLI::App* add_sweep_merge(CLI::App& sweep, SweepMergeArgs& a) {
  CLI::App* c = sweep.add_subcommand(
      "merge", "combine the output folders of smp sweep --shard K/N into the unsharded sweep's");
  c->add_option("out", a.out, "the merged output folder")->required();
  c->add_option("shards", a.shards, "every shard's output folder (holding shard.json)")->required();
  c->add_flag("!--no-figures", a.figures, "skip the PNG plots");
  c->add_flag("--quiet", a.quiet, "no summary line");
  return c;
}

int sweep_merge(const SweepMergeArgs& a) {
  // A refusal (montecarlo::MergeRefused) is main's guard's: "smp sweep merge: error: ...", exit 2.
  const montecarlo::MergedSweep merged = montecarlo::merge_shards(a.shards, a.out);
  const montecarlo::SweepDefinition& s = merged.sweep;
  // states.dot needs the skill's machine: loaded as the sweep loads it, as trial 0.
  const montecarlo::TrialLoad first = montecarlo::load_trial(s, 0);
  const std::string states_dot = montecarlo::write_sweep_outputs(
      s, merged.results,
      montecarlo::merged_outputs(merged, first.trial ? &first.trial->skill : nullptr), a.out);
  if (!first.trial)
    print_warning(kCommand, fmt::format("no states.dot: the skill did not load: {}",
                                        first.error ? first.error->text() : "?"));
  if (a.figures)
    for (const std::string& w :
         montecarlo::write_sweep_figures(s, merged.results, states_dot, a.out))
      print_warning(kCommand, w);

  const std::size_t total = merged.results.size();
  const montecarlo::SweepTally t = montecarlo::tally(merged.results);
  if (!a.quiet) {
    const montecarlo::Interval ci = montecarlo::wilson_interval(t.successes, total);
    fmt::print(
        "sweep {}: {} shards merged into {}: {}/{} succeeded ({:.1f} %, 95 % interval "
        "{:.1f}-{:.1f} %), {} false goals{}\n",
        s.name, merged.shards, a.out, t.successes, total,
        100.0 * static_cast<double>(t.successes) / static_cast<double>(total), 100.0 * ci.low,
        100.0 * ci.high, t.count(GoalOutcome::kFalsePositive),
        t.errors ? fmt::format("; {} trials could not run (see results.csv)", t.errors) : "");
    for (const std::string& line :
         montecarlo::sensitivity_lines(montecarlo::sweep_sensitivity(s, merged.results)))
      fmt::print("{}\n", line);
    if (t.count(GoalOutcome::kFalsePositive) > 0)  // and what the false goals depend on
      for (const std::string& line :
           montecarlo::sensitivity_lines(montecarlo::false_goal_sensitivity(s, merged.results)))
        fmt::print("{}\n", line);
  }
  return t.errors ? kExitFailure : kExitSuccess;
}

}  // namespace smp::cli
