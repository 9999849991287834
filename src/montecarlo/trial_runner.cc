#include "smp/montecarlo/trial_runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "smp/sim/cell_run.h"
#include "smp/sim/run_files.h"

namespace smp::montecarlo {
namespace {

// The first error of a trial's load, moved to the swept parameter's key when it is about the
// `--set NAME=VALUE` a drawn value made.
Diagnostic trial_error(const SweepDefinition& s, const TrialValues& v, const Diagnostics& d) {
  const Diagnostic* first = nullptr;
  for (const Diagnostic& m : d.all())
    if (m.severity == Severity::kError && first == nullptr) first = &m;
  Location at = first->where;
  for (const SweptParameter& p : s.parameters)  // "--set NAME=VALUE": the parameter
    if (at.file.rfind("--set " + p.name + "=", 0) == 0) at = p.where;
  const bool moved = at.file != first->where.file;
  return Diagnostic{Severity::kError, at,
                    fmt::format("trial {} (seed {}): {}", v.index, v.seed,
                                moved ? first->where.file + ": " + first->message : first->text())};
}

}  // namespace

TrialLoad load_trial(const SweepDefinition& s, std::size_t index, files::FileSnapshot* snapshot) {
  TrialLoad out;
  TrialValues v = sample_trial(s, index);
  skill::SplitOverrides sets;
  overrides_of(s, v, sets.skill, sets.world);
  sim::RunFiles files = sim::load_run_files(s.skill, s.world, sets, snapshot);
  for (const Diagnostics* d :
       {&files.skill.diagnostics, files.world ? &files.world->diagnostics : nullptr}) {
    if (d == nullptr || !d->has_errors()) continue;
    out.error = trial_error(s, v, *d);
    return out;
  }
  if (!files.ok()) {  // (a loader that refused without an error: not expected)
    out.error = Diagnostic{Severity::kError,
                           {s.file, 0, 0},
                           fmt::format("trial {} (seed {}): did not load", v.index, v.seed)};
    return out;
  }
  for (const Diagnostics* d : {&files.skill.diagnostics, &files.world->diagnostics})
    for (const Diagnostic& m : d->all())
      if (m.severity == Severity::kWarning) out.warnings.push_back(m);
  sim::WorldConfig world = std::move(*files.world->world);
  world.seed = v.seed;
  out.trial = LoadedTrial{std::move(v), std::move(*files.skill.skill), std::move(world),
                          std::move(files.world_path)};
  return out;
}

TrialRun run_trials(const SweepDefinition& s, const TrialRunOptions& options) {
  const std::size_t total = options.shard.trials(s.total_trials());  // the shard's
  std::atomic<std::size_t> next{0};  // the shard's next trial, counted within it
  std::atomic<bool> refused{false};  // a trial did not load: no further trial starts
  std::mutex mutex;                  // guards run and on_done
  TrialRun run;
  files::FileSnapshot own_files;
  sim::ModelCache own_models;
  files::FileSnapshot* const snapshot = !options.reuse  ? nullptr
                                        : options.files ? options.files
                                                        : &own_files;
  sim::ModelCache* const models = !options.reuse   ? nullptr
                                  : options.models ? options.models
                                                   : &own_models;
  const auto stopped = [&] {
    return refused.load() || (options.stop != nullptr && *options.stop != 0);
  };
  const auto worker = [&](int slot) {
    while (!stopped()) {
      const std::size_t k = next++;
      if (k >= total) return;
      const std::size_t i = options.shard.trial(k);
      const auto start = std::chrono::steady_clock::now();
      TrialLoad load = load_trial(s, i, snapshot);
      if (!load.trial) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!run.refused || i < run.refused_trial) {  // the first in trial order
          run.refused = std::move(load.error);
          run.refused_trial = i;
        }
        refused = true;
        return;
      }
      TrialResult r;
      r.values = std::move(load.trial->values);
      double physics = 0.0;  // s
      try {
        if (options.run) {
          r.summary = options.run(*load.trial, slot);
        } else {
          sim::CellRun cell_run(std::move(load.trial->skill), load.trial->world, models);
          cell_run.cell().set_profiling(options.profile);
          r.summary = cell_run.run(s.max_time);
          physics = cell_run.cell().profile().mujoco_seconds;
        }
      } catch (const std::exception& e) {
        r.error = e.what();
      }
      const double took =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::lock_guard<std::mutex> lock(mutex);
      run.trial_seconds += took;
      run.physics_seconds += physics;
      if (options.on_done) options.on_done(r);
      run.results.push_back(std::move(r));
    }
  };
  std::vector<std::thread> threads;
  for (int k = 0; k < std::max(1, options.jobs); ++k) threads.emplace_back(worker, k);
  for (std::thread& t : threads) t.join();
  std::sort(run.results.begin(), run.results.end(), [](const TrialResult& a, const TrialResult& b) {
    return a.values.index < b.values.index;
  });
  return run;
}

}  // namespace smp::montecarlo
