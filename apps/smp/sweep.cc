#include "sweep.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <thread>

#include "cli_support.h"
#include "progress.h"
#include "run.h"
#include "smp/montecarlo/sampling.h"
#include "smp/montecarlo/shard_choice.h"
#include "smp/montecarlo/sweep_outputs.h"
#include "smp/montecarlo/sweep_report.h"
#include "smp/montecarlo/sweep_sensitivity.h"
#include "smp/montecarlo/trial_runner.h"
#ifdef SMP_WITH_UR
#include "smp/ur/robot_file.h"
#include "smp/ur/ur_robot.h"
#include "smp/ursweep/emulated_ur_trials.h"
#endif

namespace smp::cli {
namespace {

namespace fs = std::filesystem;
using montecarlo::TrialResult;

// Runs the chosen trials again, one after the other, as `smp run` would with their seed and
// values, into OUT/trials/<trial>/ (trace.csv, summary.json, figures). The runs are
// deterministic, so each must end as it did in the sweep; false if one did not.
bool write_traces(const montecarlo::SweepDefinition& s, const std::string& world_path,
                  const std::vector<TrialResult>& done, const SweepArgs& a, const fs::path& out) {
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < done.size(); ++i)
    if (done[i].error.empty() && (a.traces == "all" || done[i].summary.result != "success"))
      chosen.push_back(i);  // (a trial that could not run is in results.csv's error column)
  if (chosen.empty()) return true;
  fmt::print("writing the traces of {} trial{} into {}\n", chosen.size(),
             chosen.size() == 1 ? "" : "s", (out / "trials").string());
  std::fflush(stdout);
  bool same = true;
  for (const std::size_t i : chosen) {
    const TrialResult& trial = done[i];
    const std::size_t index = trial.values.index;
    RunArgs r;
    r.skill = s.skill;
    r.world = world_path;
    r.out = (out / "trials" / fmt::format("{:03}", index)).string();
    r.seed = static_cast<std::int64_t>(trial.values.seed);
    r.sets = montecarlo::override_texts(s, trial.values);
    r.max_time = s.max_time;
    r.figures = a.figures;
    r.quiet = true;
    fmt::print("trial {}: ", index);
    std::fflush(stdout);
    const int rc = run(r);
    const int expected = trial.summary.result == "success" ? 0 : 1;
    if (rc != expected) {
      print_error("sweep",
                  fmt::format("trial {} ended {} when run again (exit {}): not reproducible", index,
                              trial.summary.result, rc));
      same = false;
    }
  }
  return same;
}

}  // namespace

CLI::App* add_sweep(CLI::App& app, SweepArgs& a) {
  CLI::App* s = app.add_subcommand("sweep", "run a sweep file's trials in the simulated cell");
  CLI::Option* file =
      s->add_option("file", a.file, "sweep file (sweeps/*.yaml, experiments/*.yaml)");
  s->add_option("-j,--jobs", a.jobs, "trials run at once (default: every core; at most the trials)")
      ->check(whole_number(1, kMaxJobs));
  s->add_option("--trials", a.trials, "trials (per grid point), instead of the file's")
      ->check(whole_number(1, static_cast<long long>(montecarlo::kMaxTrials)));
  s->add_option("--out", a.out, "output folder (default: runs/<sweep>-<timestamp>)");
  s->add_flag("!--no-figures", a.figures, "skip the PNG plots");
  s->add_flag("--quiet", a.quiet, "no progress line");
  s->add_option("--traces", a.traces,
                "afterwards, run these trials again with their trace and figures into "
                "OUT/trials/<trial>/: none, failed or all (with --ursim: the driver's trace "
                "and summary, recorded as the trial runs)")
      ->check(CLI::IsMember({"none", "failed", "all"}));
  s->add_option("--shard", a.shard,
                "run only shard K of N (the trials i with i % N == K - 1) and write shard.json "
                "for `smp sweep merge`: K/N, slurm (a job array's task) or k8s (an Indexed Job's "
                "pod)");
#ifdef SMP_WITH_UR
  s->add_option("--ursim", a.ursim,
                "a UR robot file: run each trial in real time over UR's protocols, the trial's "
                "world behind an emulated controller (smp ursim) on 127.0.0.60 + job and the "
                "driver against it (docs/hardware-ur.md)")
      ->check(CLI::ExistingFile);
#endif
  // The file is required unless `smp sweep rerun` is what was asked (as ->required() says it).
  s->parse_complete_callback([s, file] {
    if (file->count() == 0 && s->get_subcommands().empty())
      throw CLI::RequiredError(file->get_name());
  });
  return s;
}

int sweep(const SweepArgs& a) {
  // The sweep, skill and world files are read once, here and by the first trial: every trial
  // loads those texts, and shard.json records their digests.
  files::FileSnapshot snapshot;
  montecarlo::SweepLoad loaded = montecarlo::load_sweep_file(a.file, &snapshot);
  if (print_diagnostics(loaded.diagnostics)) return 2;
  montecarlo::SweepDefinition& s = *loaded.sweep;
  if (a.trials > 0) s.trials = a.trials;
  const std::size_t total = s.total_trials();
  if (const auto problem = s.trial_count_problem()) {  // --trials times the grid points
    print_error("sweep", fmt::format("--trials {} makes {}", a.trials, *problem));
    return kExitBadInput;
  }
  std::optional<montecarlo::TrialShard> shard;
  std::string shard_source;
  if (!a.shard.empty()) {
    const montecarlo::ShardChoice c =
        montecarlo::choose_shard(a.shard, total, [](const char* v) { return std::getenv(v); });
    if (!c.shard) {
      print_error("sweep", c.error);
      return kExitBadInput;
    }
    shard = c.shard;
    shard_source = c.source;
  }
  const std::size_t share = shard ? shard->trials(total) : total;  // the trials this run runs
  // The first trial's values are checked before anything is written; every later trial's
  // as a worker reaches it.
  const montecarlo::TrialLoad first = montecarlo::load_trial(s, 0, &snapshot);
  if (first.error) {
    fmt::print(stderr, "{}\n", first.error->text());
    return 2;
  }
  for (const Diagnostic& w : first.warnings)  // the first trial's, as an example of them all
    fmt::print(stderr, "trial 0: {}\n", w.text());
  const std::string& world_path = first.trial->world_path;
#ifdef SMP_WITH_UR
  // Over UR's protocols: the robot file read once, every worker's controller on its own address.
  std::optional<ursweep::EmulatedUrSlots> slots;
  if (!a.ursim.empty()) {
    if (first.trial->world.robot != sim::RobotKind::kUr5e) {
      print_error("sweep", fmt::format("--ursim {}: the world {} has no UR arm (robot: ur5e)",
                                       a.ursim, world_path));
      return kExitBadInput;
    }
    ur::RobotLoad robot = ur::load_robot_file(a.ursim);
    if (print_diagnostics(robot.diagnostics)) return 2;
    slots.emplace();
    slots->robot = *robot.robot;
    slots->robot_path = a.ursim;
    slots->max_time = s.max_time;
    ur::quiet_client_library();  // its INFO lines are not the sweep's
  }
#endif

  // Jobs: as asked (or every core), but no more than there are trials to run at once.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int asked = a.jobs > 0 ? a.jobs : cores;
  int jobs = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(asked), share));
#ifdef SMP_WITH_UR
  if (slots && jobs > ursweep::EmulatedUrSlots::kMaxWorkers) {
    print_error("sweep", fmt::format("--ursim: -j {}: at most {} emulated controllers at once",
                                     jobs, ursweep::EmulatedUrSlots::kMaxWorkers));
    return kExitBadInput;
  }
#endif
  if (!a.quiet && a.jobs > 0 && jobs < asked)
    fmt::print("sweep: -j {}: {} job{}, one per trial\n", asked, jobs, jobs == 1 ? "" : "s");
  if (!a.quiet && jobs > cores)
    print_warning("sweep", fmt::format("{} jobs on {} cores: the trials take turns", jobs, cores));
  const std::string out = a.out.empty() ? default_out_folder(s.name) : a.out;
  fs::create_directories(out);
#ifdef SMP_WITH_UR
  // Over the protocols a trial cannot be run again as it ran: its trace is recorded as it runs.
  if (slots && a.traces != "none") {
    slots->trace_folder = (fs::path(out) / "trials").string();
    slots->traces_of_failures_only = a.traces == "failed";
  }
#endif
  if (!a.quiet && shard) {
    fmt::print(
        "sweep {} shard {} ({}): {} of {} trials of {} ({} grid points): trials {} (seed "
        "{} + trial), {} at once, output in {}\n",
        s.name, montecarlo::shard_name(*shard), shard_source, share, total, s.skill,
        s.grid_points(), montecarlo::shard_trials_text(*shard, total), s.seed, jobs, out);
    std::fflush(stdout);
  } else if (!a.quiet) {
    // Without -j, say where the number of jobs came from.
    const std::string why = a.jobs > 0 ? ""
                                       : fmt::format(" (no -j: the machine's {} core{}{})", cores,
                                                     cores == 1 ? "" : "s",
                                                     jobs < cores ? ", at most one per trial" : "");
    fmt::print(
        "sweep {}: {} trials of {} ({} grid points), seeds {}..{}, {} at once{}, output in {}\n",
        s.name, total, s.skill, s.grid_points(), s.seed, s.seed + total - 1, jobs, why, out);
    std::fflush(stdout);
  }

  Progress progress(share, a.quiet);
  std::optional<StopSignals> signals(std::in_place);  // Ctrl-C: no further trial starts
  montecarlo::TrialRunOptions options;
  options.jobs = jobs;
  options.stop = StopSignals::flag();
  options.files = &snapshot;
  if (shard) options.shard = *shard;
#ifdef SMP_WITH_UR
  if (slots) {
    options.run = [&](montecarlo::LoadedTrial& trial, int slot) {
      return ursweep::run_on_emulated_ur(trial, *slots, slot);
    };
    if (!a.quiet)
      fmt::print(
          "  each trial in real time over UR's protocols: an emulated controller on "
          "127.0.0.{}{}, the driver with {}\n",
          slots->first_host, jobs > 1 ? fmt::format("-{}", slots->first_host + jobs - 1) : "",
          a.ursim);
    std::fflush(stdout);
  }
#endif
  options.on_done = [&](const TrialResult& r) {
    progress.done(r.error.empty() && r.summary.result == "success");
  };
  montecarlo::TrialRun ran = montecarlo::run_trials(s, options);
  signals.reset();
  const double wall = progress.seconds();
  if (ran.refused) {
    fmt::print(stderr, "{}\n", ran.refused->text());
    return 2;
  }

  const std::vector<TrialResult>& done = ran.results;
  const bool interrupted = done.size() < share;
  // results.csv, summary.json, states.dot and a shard's shard.json: its digests are those of the
  // texts the trials ran (the snapshot), not of the files as they may be now.
  montecarlo::SweepOutputOptions outputs;
  outputs.timing = {wall, jobs};
  outputs.world_path = world_path;
  outputs.skill = &first.trial->skill;
  outputs.shard = shard;
  outputs.snapshot = &snapshot;
  outputs.ursim_robot = a.ursim;
  const std::string states_dot = montecarlo::write_sweep_outputs(s, done, outputs, out);
  if (a.figures)
    for (const std::string& w : montecarlo::write_sweep_figures(s, done, states_dot, out))
      print_warning("sweep", w);

  const montecarlo::SweepTally t = montecarlo::tally(done);
  const std::size_t successes = t.successes, errors = t.errors;
  const std::size_t false_goals = t.count(GoalOutcome::kFalsePositive);
  const std::vector<double>& times = t.goal_times;
  const montecarlo::Interval ci = montecarlo::wilson_interval(successes, done.size());
  const std::string time_text =
      times.empty()
          ? "no insertion"
          : fmt::format("insertion time median {:.2f} s, p95 {:.2f} s",
                        montecarlo::quantile(times, 0.5), montecarlo::quantile(times, 0.95));
  fmt::print(
      "sweep {}: {}/{} succeeded ({:.1f} %, 95 % interval {:.1f}-{:.1f} %), {} false goals, "
      "{}; {:.1f} trials/min with {} job{}{}{}\n",
      s.name, successes, done.size(),
      done.empty() ? 0.0
                   : 100.0 * static_cast<double>(successes) / static_cast<double>(done.size()),
      100.0 * ci.low, 100.0 * ci.high, false_goals, time_text,
      60.0 * static_cast<double>(done.size()) / std::max(wall, 1e-9), jobs, jobs == 1 ? "" : "s",
      errors ? fmt::format("; {} trials could not run (see results.csv)", errors) : "",
      interrupted ? fmt::format("; interrupted after {} of {} trials", done.size(), share) : "");
  // What the failures depend on (none printed without failures or a drawn parameter).
  for (const std::string& line :
       montecarlo::sensitivity_lines(montecarlo::sweep_sensitivity(s, done)))
    fmt::print("{}\n", line);
  if (false_goals > 0)  // and what the false goals depend on
    for (const std::string& line :
         montecarlo::sensitivity_lines(montecarlo::false_goal_sensitivity(s, done)))
      fmt::print("{}\n", line);
  std::fflush(stdout);
  const bool traced = a.traces == "none" || interrupted || !a.ursim.empty() ||
                      write_traces(s, world_path, done, a, out);
  return (errors || interrupted || !traced) ? 1 : 0;
}

}  // namespace smp::cli
