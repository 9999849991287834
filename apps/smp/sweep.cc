#include "sweep.h"

#include <fmt/format.h>
#include <unistd.h>  // isatty

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "run.h"
#include "smp/sim/cell_run.h"
#include "smp/sim/world_file.h"
#include "smp/skill/loader.h"
#include "smp/sweep/sweep_report.h"

namespace smp::cli {
namespace {

namespace fs = std::filesystem;
using sweep::TrialResult;

volatile std::sig_atomic_t g_interrupted = 0;
void on_interrupt(int) { g_interrupted = 1; }

struct Trial {
  sweep::TrialValues values;
  SkillDefinition skill;
  sim::WorldConfig world;
  std::vector<std::string> sets;  // its values as `smp run --set name=value`
};

// Loads every trial's skill and world with its values. A value the loaders refuse is reported
// at the parameter's place in the sweep file. Nothing when a trial does not load. world_path:
// the world file the trials use.
std::optional<std::vector<Trial>> load_trials(const sweep::SweepDefinition& s, std::string& world_path) {
  std::vector<Trial> trials;
  trials.reserve(s.total_trials());
  std::vector<Override> skill_sets, world_sets;
  world_path = s.world;
  for (std::size_t i = 0; i < s.total_trials(); ++i) {
    sweep::TrialValues v = sweep::sample_trial(s, i);
    sweep::overrides_of(s, v, skill_sets, world_sets);
    LoadResult skill = load_skill_file(s.skill, skill_sets);
    std::optional<sim::WorldLoad> world;
    if (skill.skill) {
      if (world_path.empty()) world_path = default_world(s.skill, skill.skill->name);
      world = sim::load_world_file(world_path, world_sets);
    }
    for (const Diagnostics* d : {&skill.diagnostics, world ? &world->diagnostics : nullptr}) {
      if (d == nullptr || !d->has_errors()) continue;
      const Diagnostic* first = nullptr;
      for (const Diagnostic& m : d->all())
        if (m.severity == Severity::kError && first == nullptr) first = &m;
      Location at = first->where;
      for (const sweep::SweptParameter& p : s.parameters)  // "--set NAME=VALUE": the parameter
        if (at.file.rfind("--set " + p.name + "=", 0) == 0) at = p.where;
      const bool moved = at.file != first->where.file;
      fmt::print(stderr, "{}\n",
                 Diagnostic{Severity::kError, at,
                            fmt::format("trial {} (seed {}): {}", i, v.seed,
                                        moved ? first->where.file + ": " + first->message : first->text())}
                     .text());
      return std::nullopt;
    }
    if (!skill.skill) return std::nullopt;
    world->world->seed = v.seed;
    std::vector<std::string> sets;
    for (const auto* list : {&skill_sets, &world_sets})
      for (const Override& o : *list) sets.push_back(o.name + "=" + o.value);
    trials.push_back({std::move(v), std::move(*skill.skill), *world->world, std::move(sets)});
  }
  return trials;
}

std::string default_out(const std::string& name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return (fs::path("runs") / (name + "-" + stamp)).string();
}

// The progress line on stderr: redrawn in place on a terminal, every 10 % in a log.
class Progress {
 public:
  Progress(std::size_t total, bool quiet) : total_(total), quiet_(quiet), tty_(::isatty(2) != 0) {}

  void done(bool success) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    successes_ += success ? 1 : 0;
    if (quiet_) return;
    const double elapsed = seconds();
    const double rate = 60.0 * static_cast<double>(done_) / std::max(elapsed, 1e-9);  // per minute
    const double eta = static_cast<double>(total_ - done_) / std::max(rate, 1e-9) * 60.0;
    const std::size_t step = std::max<std::size_t>(1, total_ / 10);
    if (!tty_ && done_ % step != 0 && done_ != total_) return;
    const int width = 30;
    const int filled = static_cast<int>(width * done_ / std::max<std::size_t>(total_, 1));
    fmt::print(stderr, "{}[{}{}] {}/{} trials, {:.1f} % success, {:.1f} trials/min, {:.0f} s left{}",
               tty_ ? "\r" : "", std::string(filled, '#'), std::string(width - filled, '.'), done_,
               total_, 100.0 * static_cast<double>(successes_) / static_cast<double>(done_), rate,
               eta, tty_ ? (done_ == total_ ? "\n" : "") : "\n");
    std::fflush(stderr);
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::mutex mutex_;
  std::size_t total_, done_ = 0, successes_ = 0;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// Runs the chosen trials again, one after the other, as `smp run` would with their seed and
// values, into OUT/trials/<trial>/ (trace.csv, summary.json, figures). The runs are
// deterministic, so each must end as it did in the sweep; false if one did not.
bool write_traces(const sweep::SweepDefinition& s, const std::string& world_path,
                  const std::vector<Trial>& trials, const std::vector<TrialResult>& done,
                  const SweepArgs& a, const fs::path& out) {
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
    RunArgs r;
    r.skill = s.skill;
    r.world = world_path;
    r.out = (out / "trials" / fmt::format("{:03}", i)).string();
    r.seed = static_cast<std::int64_t>(trials[i].values.seed);
    r.sets = trials[i].sets;
    r.max_time = s.max_time;
    r.figures = a.figures;
    r.quiet = true;
    fmt::print("trial {}: ", i);
    std::fflush(stdout);
    const int rc = run(r);
    const int expected = done[i].summary.result == "success" ? 0 : 1;
    if (rc != expected) {
      fmt::print(stderr, "smp sweep: error: trial {} ended {} when run again (exit {}): not reproducible\n",
                 i, done[i].summary.result, rc);
      same = false;
    }
  }
  return same;
}

}  // namespace

CLI::App* add_sweep(CLI::App& app, SweepArgs& a) {
  CLI::App* s = app.add_subcommand("sweep", "run a sweep file's trials in the simulated cell");
  s->add_option("file", a.file, "sweep file (sweeps/*.yaml, experiments/*.yaml)")->required();
  s->add_option("-j,--jobs", a.jobs, "trials run at once (default: every core)")->check(CLI::NonNegativeNumber);
  s->add_option("--trials", a.trials, "trials (per grid point), instead of the file's")->check(CLI::PositiveNumber);
  s->add_option("--out", a.out, "output folder (default: runs/<sweep>-<timestamp>)");
  s->add_flag("!--no-figures", a.figures, "skip the PNG plots");
  s->add_flag("--quiet", a.quiet, "no progress line");
  s->add_option("--traces", a.traces,
                "afterwards, run these trials again with their trace and figures into "
                "OUT/trials/<trial>/: none, failed or all")
      ->check(CLI::IsMember({"none", "failed", "all"}));
  return s;
}

int sweep(const SweepArgs& a) {
  sweep::SweepLoad loaded = sweep::load_sweep_file(a.file);
  for (const Diagnostic& m : loaded.diagnostics.all()) fmt::print(stderr, "{}\n", m.text());
  if (!loaded.sweep) return 2;
  sweep::SweepDefinition& s = *loaded.sweep;
  if (a.trials > 0) s.trials = a.trials;
  std::string world_path;
  auto trials = load_trials(s, world_path);
  if (!trials) return 2;

  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::string out = a.out.empty() ? default_out(s.name) : a.out;
  fs::create_directories(out);
  if (!a.quiet) {
    fmt::print("sweep {}: {} trials of {} ({} grid points), seeds {}..{}, {} at once, output in {}\n",
               s.name, trials->size(), s.skill, s.grid_points(), s.seed, s.seed + trials->size() - 1,
               jobs, out);
    std::fflush(stdout);
  }

  std::vector<std::optional<TrialResult>> results(trials->size());
  std::atomic<std::size_t> next{0};
  Progress progress(trials->size(), a.quiet);
  g_interrupted = 0;
  const auto previous_int = std::signal(SIGINT, on_interrupt);
  const auto previous_term = std::signal(SIGTERM, on_interrupt);
  const auto worker = [&] {
    for (std::size_t i = next++; i < trials->size() && !g_interrupted; i = next++) {
      Trial& t = (*trials)[i];
      TrialResult r;
      r.values = t.values;
      try {
        sim::CellRun run(std::move(t.skill), t.world);
        r.summary = run.run(s.max_time);
      } catch (const std::exception& e) {
        r.error = e.what();
      }
      progress.done(r.error.empty() && r.summary.result == "success");
      results[i] = std::move(r);
    }
  };
  std::vector<std::thread> threads;
  for (int k = 0; k < jobs; ++k) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  const double wall = progress.seconds();

  std::vector<TrialResult> done;
  for (auto& r : results)
    if (r) done.push_back(std::move(*r));
  const bool interrupted = done.size() < results.size();
  write_file(fs::path(out) / "results.csv", sweep::results_csv(s, done));
  write_file(fs::path(out) / "summary.json", sweep::summary_json(s, done, {wall, jobs}));
  if (a.figures && !done.empty()) {
    try {
      sweep::write_success_plots(s, done, out);
    } catch (const std::exception& e) {
      fmt::print(stderr, "smp sweep: warning: no plots: {}\n", e.what());
    }
  }

  const sweep::SweepTally t = sweep::tally(done);
  const std::size_t successes = t.successes, errors = t.errors;
  const std::size_t false_goals = t.count(sweep::GoalOutcome::kFalsePositive);
  const std::vector<double>& times = t.goal_times;
  const sweep::Interval ci = sweep::wilson_interval(successes, done.size());
  const std::string time_text =
      times.empty() ? "no insertion"
                    : fmt::format("insertion time median {:.2f} s, p95 {:.2f} s", sweep::quantile(times, 0.5),
                                  sweep::quantile(times, 0.95));
  fmt::print("sweep {}: {}/{} succeeded ({:.1f} %, 95 % interval {:.1f}-{:.1f} %), {} false goals, "
             "{}; {:.1f} trials/min with {} job{}{}{}\n",
             s.name, successes, done.size(),
             done.empty() ? 0.0 : 100.0 * static_cast<double>(successes) / static_cast<double>(done.size()),
             100.0 * ci.low, 100.0 * ci.high, false_goals, time_text,
             60.0 * static_cast<double>(done.size()) / std::max(wall, 1e-9), jobs, jobs == 1 ? "" : "s",
             errors ? fmt::format("; {} trials could not run (see results.csv)", errors) : "",
             interrupted ? fmt::format("; interrupted after {} of {} trials", done.size(), results.size()) : "");
  std::fflush(stdout);
  const bool traced = a.traces == "none" || interrupted || write_traces(s, world_path, *trials, done, a, out);
  return (errors || interrupted || !traced) ? 1 : 0;
}

}  // namespace smp::cli
