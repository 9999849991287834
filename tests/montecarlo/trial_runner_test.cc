// montecarlo::run_trials: a sweep's trials in the simulated cell, loaded as the workers reach them.
#include "smp/montecarlo/trial_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "smp/sim/run_files.h"

namespace smp::montecarlo {
namespace {

// A sweep file beside tests/sweep_files/smoke.yaml (relative skill path), 0.2 s per trial.
SweepDefinition sweep_of(const std::string& parameters, int trials = 2) {
  const SweepLoad l = load_sweep_text(
      "sweep: t\nskill: ../../skills/dconnector_9pin.yaml\ntrials: " + std::to_string(trials) +
          "\nseed: 40\nmax_time: 0.2 s\nparameters:\n" + parameters,
      std::string(SMP_SOURCE_DIR) + "/tests/sweep_files/t.yaml");
  EXPECT_TRUE(l.sweep) << l.diagnostics.text();
  return *l.sweep;
}

const std::string kDrawn =
    "  start.position_error.x: {uniform: [-1 mm, 1 mm]}\n"
    "  approach_speed: {grid: [5 mm/s, 8 mm/s]}\n";

TEST(TrialRunner, LoadsATrialWithItsValuesSeedAndTheSkillsDefaultWorld) {
  const SweepDefinition s = sweep_of(kDrawn);
  const TrialLoad l = load_trial(s, 3);
  ASSERT_TRUE(l.trial) << (l.error ? l.error->text() : "");
  EXPECT_FALSE(l.error);
  EXPECT_EQ(l.trial->values.index, 3u);
  EXPECT_EQ(l.trial->world.seed, 43u);  // the sweep's seed + the trial
  EXPECT_EQ(l.trial->values.texts, sample_trial(s, 3).texts);
  EXPECT_EQ(l.trial->world.start.position_error.x(), sample_trial(s, 3).numbers[0]);
  EXPECT_EQ(l.trial->world_path, sim::default_world_path(s.skill, l.trial->skill.name));
}

TEST(TrialRunner, ResultsAreInTrialOrderAndTheSameForAnyJobs) {
  const SweepDefinition s = sweep_of(kDrawn);  // 2 grid points x 2 trials
  std::size_t calls = 0;
  TrialRunOptions one;
  one.on_done = [&](const TrialResult&) { ++calls; };  // one call at a time: no lock needed
  const TrialRun a = run_trials(s, one);
  EXPECT_EQ(calls, 4u);
  TrialRunOptions two;
  two.jobs = 2;
  const TrialRun b = run_trials(s, two);
  EXPECT_FALSE(a.refused);
  EXPECT_FALSE(b.refused);
  ASSERT_EQ(a.results.size(), 4u);
  ASSERT_EQ(b.results.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const TrialResult& x = a.results[i];
    const TrialResult& y = b.results[i];
    EXPECT_EQ(x.values.index, i);
    EXPECT_EQ(y.values.index, i);
    EXPECT_EQ(x.error, "");
    EXPECT_EQ(x.summary.seed, 40 + i);
    EXPECT_EQ(x.values.texts, y.values.texts);
    EXPECT_EQ(x.summary.final_state, y.summary.final_state);
    EXPECT_EQ(x.summary.sim_time_s, y.summary.sim_time_s);
    EXPECT_EQ(x.summary.peak_force_n, y.summary.peak_force_n);  // bit for bit
    EXPECT_EQ(*x.summary.insertion_depth_m, *y.summary.insertion_depth_m);
  }
  EXPECT_EQ(results_csv(s, a.results), results_csv(s, b.results));
}

TEST(TrialRunner, AGivenRunnerRunsEachLoadedTrialOnceOnItsWorkersSlot) {
  const SweepDefinition s = sweep_of(kDrawn, 3);  // 2 grid points x 3 trials: 0-5
  std::mutex mutex;
  std::map<std::size_t, int> slot_of;  // trial: the slot it ran on
  std::map<std::thread::id, std::set<int>> slots_of_thread;
  TrialRunOptions options;
  options.jobs = 3;
  options.run = [&](LoadedTrial& trial, int slot) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      EXPECT_EQ(slot_of.count(trial.values.index), 0u) << "trial " << trial.values.index;
      slot_of[trial.values.index] = slot;
      slots_of_thread[std::this_thread::get_id()].insert(slot);
    }
    if (trial.values.index == 4) throw std::runtime_error("the emulator's port is in use");
    RunSummary r;
    r.result = "success";
    r.final_state = trial.skill.name;
    r.seed = trial.world.seed;  // the trial's, as loaded
    r.sim_time_s = trial.world.start.position_error.x();
    return r;
  };
  const TrialRun run = run_trials(s, options);
  ASSERT_EQ(run.results.size(), 6u);
  EXPECT_FALSE(run.refused);
  for (std::size_t i = 0; i < 6; ++i) {
    const TrialResult& r = run.results[i];
    EXPECT_EQ(r.values.index, i);
    ASSERT_EQ(slot_of.count(i), 1u);
    EXPECT_GE(slot_of[i], 0);
    EXPECT_LT(slot_of[i], 3);
    if (i == 4) {
      EXPECT_EQ(r.error, "the emulator's port is in use");  // the trial's error, not the sweep's
      continue;
    }
    EXPECT_EQ(r.error, "");
    EXPECT_EQ(r.summary.seed, 40 + i);
    EXPECT_EQ(r.summary.final_state, "dconnector_9pin");
    EXPECT_EQ(r.summary.sim_time_s, sample_trial(s, i).numbers[0]);  // the drawn value, loaded
  }
  for (const auto& [thread, slots] : slots_of_thread)  // a worker keeps its slot
    EXPECT_EQ(slots.size(), 1u);
}

TEST(TrialRunner, ABadValueStopsTheSweepAtItsTrialAndIsReportedAtTheParameter) {
  // Trial 1 draws the grid's second value, which the world refuses.
  const SweepDefinition s =
      sweep_of("  approach_speed: 5 mm/s\n  dsub.clearance: {grid: [0.1 mm, -0.1 mm]}\n", 1);
  const TrialLoad bad = load_trial(s, 1);
  ASSERT_TRUE(bad.error);
  EXPECT_FALSE(bad.trial);
  TrialRunOptions options;  // one job: trial 0 runs, trial 1 stops the sweep
  const TrialRun r = run_trials(s, options);
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.refused_trial, 1u);
  EXPECT_EQ(r.refused->text(), bad.error->text());
  EXPECT_EQ(r.refused->where.file, s.file);
  EXPECT_EQ(r.refused->where.line, s.parameters[1].where.line);  // the parameter's key
  EXPECT_EQ(r.refused->where.column, s.parameters[1].where.column);
  EXPECT_EQ(r.refused->message,
            "trial 1 (seed 41): --set dsub.clearance=-0.1 mm: dsub.clearance = -0.0001 m "
            "is out of range (0, 0.002] m");
  ASSERT_EQ(r.results.size(), 1u);
  EXPECT_EQ(r.results[0].values.index, 0u);
}

TEST(TrialRunner, TheStopFlagStartsNoFurtherTrial) {
  const SweepDefinition s = sweep_of(kDrawn);
  volatile std::sig_atomic_t stop = 0;
  TrialRunOptions options;
  options.stop = &stop;
  options.on_done = [&](const TrialResult&) { stop = 1; };  // after the first
  const TrialRun r = run_trials(s, options);
  ASSERT_EQ(r.results.size(), 1u);
  EXPECT_EQ(r.results[0].values.index, 0u);
  EXPECT_FALSE(r.refused);
  EXPECT_EQ(run_trials(s, options).results.size(), 0u);  // already set: none starts
}

TEST(TrialRunner, AShardRunsItsTrialsOnlyAsTheWholeRunRanThem) {
  const SweepDefinition s = sweep_of(kDrawn, 3);  // 2 grid points x 3 trials: 0-5
  TrialRunOptions whole;
  whole.jobs = 2;
  const TrialRun all = run_trials(s, whole);
  ASSERT_EQ(all.results.size(), 6u);
  std::vector<TrialResult> merged;
  for (std::size_t k = 0; k < 4; ++k) {  // shards 1/4 (trials 0, 4) ... 4/4 (trial 3)
    TrialRunOptions part;
    part.jobs = 2;
    part.shard = TrialShard{k, 4};
    const TrialRun r = run_trials(s, part);
    EXPECT_FALSE(r.refused);
    ASSERT_EQ(r.results.size(), k < 2 ? 2u : 1u);
    for (std::size_t i = 0; i < r.results.size(); ++i)
      EXPECT_EQ(r.results[i].values.index, k + 4 * i);
    merged.insert(merged.end(), r.results.begin(), r.results.end());
  }
  std::sort(merged.begin(), merged.end(), [](const TrialResult& a, const TrialResult& b) {
    return a.values.index < b.values.index;
  });
  EXPECT_EQ(results_csv(s, merged), results_csv(s, all.results));  // bit for bit
}

}  // namespace
}  // namespace smp::montecarlo
