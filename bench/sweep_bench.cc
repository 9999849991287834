// A sweep's speed (montecarlo::run_trials), before and now side by side in one run: "before"
// reads each trial's skill and world files from disk and compiles its MuJoCo model again (the
// code before the snapshot and the model cache), "now" reads them once and compiles once per
// geometry (TrialRunOptions::reuse). Each reports, over the sweep's first trials:
//   trials_per_min       trials a minute with 2 jobs (the goal for the fast DE-9: 1500)
//   rtf_per_core         simulated seconds per wall second and core
//   outside_physics_pct  (BM_SweepShare, 1 job, profiled) the share of a trial's wall time
//                        outside MuJoCo's step functions: loading, compiling, the skill's cycle,
//                        the cell's own work (goal: 10 or less)
// BM_Sweep{Speed,Share}/dconnector_9pin_fast: sweeps/dconnector_9pin_fast.yaml, the fast DE-9.
// BM_Sweep{Speed,Share}/peg_in_hole_fast: sweeps/peg_in_hole_fast.yaml, the round peg, the
//   slowest sweep (a hole of many wall pieces).
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "smp/montecarlo/trial_runner.h"

namespace smp::montecarlo {
namespace {

SweepDefinition sweep_of(const std::string& name, int trials) {
  SweepLoad l = load_sweep_file(std::string(SMP_SOURCE_DIR) + "/sweeps/" + name + ".yaml");
  if (!l.sweep) throw std::runtime_error(l.diagnostics.text());
  l.sweep->trials = trials;
  return *l.sweep;
}

void BM_SweepSpeed(benchmark::State& state, const std::string& name, int trials, bool reuse) {
  const SweepDefinition s = sweep_of(name, trials);
  double wall = 0.0, simulated = 0.0;
  std::size_t done = 0, seated = 0;
  for (auto _ : state) {
    TrialRunOptions o;
    o.jobs = 2;
    o.reuse = reuse;
    const auto start = std::chrono::steady_clock::now();
    const TrialRun run = run_trials(s, o);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const TrialResult& r : run.results) {
      simulated += r.summary.sim_time_s;
      seated += r.summary.seated.value_or(false);
    }
    done += run.results.size();
  }
  state.counters["trials_per_min"] = 60.0 * static_cast<double>(done) / wall;
  state.counters["rtf_per_core"] = simulated / (2.0 * wall);
  state.counters["seated_pct"] = 100.0 * static_cast<double>(seated) / static_cast<double>(done);
}

void BM_SweepShare(benchmark::State& state, const std::string& name, int trials, bool reuse) {
  const SweepDefinition s = sweep_of(name, trials);
  double trial = 0.0, physics = 0.0;
  for (auto _ : state) {
    TrialRunOptions o;
    o.jobs = 1;
    o.reuse = reuse;
    o.profile = true;
    const TrialRun run = run_trials(s, o);
    trial += run.trial_seconds;
    physics += run.physics_seconds;
  }
  state.counters["outside_physics_pct"] = 100.0 * (1.0 - physics / trial);
}

#define SMP_SWEEP_BENCH(kind, name, trials)                    \
  BENCHMARK_CAPTURE(kind, name##_before, #name, trials, false) \
      ->Iterations(1)                                          \
      ->Unit(benchmark::kSecond);                              \
  BENCHMARK_CAPTURE(kind, name##_now, #name, trials, true)->Iterations(1)->Unit(benchmark::kSecond)

SMP_SWEEP_BENCH(BM_SweepSpeed, dconnector_9pin_fast, 120);
SMP_SWEEP_BENCH(BM_SweepSpeed, peg_in_hole_fast, 40);
SMP_SWEEP_BENCH(BM_SweepShare, dconnector_9pin_fast, 40);
SMP_SWEEP_BENCH(BM_SweepShare, peg_in_hole_fast, 16);

}  // namespace
}  // namespace smp::montecarlo
