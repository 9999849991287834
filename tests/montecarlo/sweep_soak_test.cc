// A soak that CI can afford (the long one is experiments/soak.sh, docs/results.md "Soak"):
// 300 trials on one thread with the resident memory read as each ends. From the first quarter
// to the last it grows less than half what one leaked cell model, or its data, per trial would
// add over the trials between them, the leak's cost read from the trials' own model.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "smp/montecarlo/trial_runner.h"
#include "smp/sim/mjcf.h"
#include "smp/sim/model_cache.h"

namespace smp::montecarlo {
namespace {

// ASan holds freed memory in its quarantine (256 MB): resident memory grows by design there.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSoakUnderAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSoakUnderAsan = true;
#else
constexpr bool kSoakUnderAsan = false;
#endif
#else
constexpr bool kSoakUnderAsan = false;
#endif

// This process's resident memory (KiB), from /proc/self/status's VmRSS.
long soak_resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  long kib = -1;
  while (status >> key) {
    if (key == "VmRSS:") {
      status >> kib;
      break;
    }
    status.ignore(1 << 20, '\n');
  }
  return kib;
}

long soak_median(std::vector<long> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(SweepSoak, ResidentMemoryStaysFlatOver300Trials) {
  if (kSoakUnderAsan) GTEST_SKIP() << "ASan's quarantine keeps freed memory resident";
  // 2 grid points x 150 trials of 0.2 s (the edge search), a start error drawn per trial.
  const SweepLoad l = load_sweep_text(
      "sweep: soak\nskill: ../../skills/dconnector_9pin.yaml\ntrials: 150\nseed: 900\n"
      "max_time: 0.2 s\nparameters:\n  start.position_error.x: {uniform: [-1 mm, 1 mm]}\n"
      "  approach_speed: {grid: [5 mm/s, 8 mm/s]}\n",
      std::string(SMP_SOURCE_DIR) + "/tests/sweep_files/soak.yaml");
  ASSERT_TRUE(l.sweep) << l.diagnostics.text();
  sim::ModelCache models;
  std::vector<long> rss;  // KiB, after each trial
  rss.reserve(l.sweep->total_trials());
  TrialRunOptions options;
  options.models = &models;
  options.on_done = [&](const TrialResult&) { rss.push_back(soak_resident_kib()); };
  const TrialRun run = run_trials(*l.sweep, options);
  ASSERT_FALSE(run.refused);
  ASSERT_EQ(rss.size(), 300u);
  for (const TrialResult& r : run.results) EXPECT_EQ(r.error, "") << r.values.index;

  // One leaked cell: trial 0's model (each trial gets a copy) or its data, whichever is the
  // smaller, in the bytes of its main buffer (the data's stack left out: the bound is the
  // tighter for it; an mjData leaked per trial here measured 4.6 MB resident, stack and all).
  const TrialLoad t0 = load_trial(*l.sweep, 0);
  ASSERT_TRUE(t0.trial);
  const sim::MjModelPtr m = models.model(t0.trial->world, sim::make_layout(t0.trial->world));
  mjData* d = mj_makeData(m.get());
  ASSERT_NE(d, nullptr);
  const double leak_kib = std::min(m->nbuffer, d->nbuffer) / 1024.0;
  mj_deleteData(d);

  const std::size_t q = rss.size() / 4;
  const long first = soak_median({rss.begin(), rss.begin() + static_cast<long>(q)});
  const long last = soak_median({rss.end() - static_cast<long>(q), rss.end()});
  const double between = static_cast<double>(rss.size() - q);  // trials from quarter to quarter
  const double bound_kib = 0.5 * between * leak_kib;
  RecordProperty("rss_first_quarter_kib", std::to_string(first));
  RecordProperty("rss_last_quarter_kib", std::to_string(last));
  RecordProperty("leak_per_trial_kib", std::to_string(leak_kib));
  EXPECT_LT(static_cast<double>(last - first), bound_kib)
      << "RSS " << first << " KiB in the first quarter, " << last << " KiB in the last; one "
      << "leaked model or data per trial (" << leak_kib << " KiB) would add " << between * leak_kib
      << " KiB";
  std::printf(
      "soak: RSS %ld KiB (first quarter) -> %ld KiB (last), bound %.0f KiB (a leak of "
      "%.0f KiB per trial would add %.0f)\n",
      first, last, bound_kib, leak_kib, between * leak_kib);
}

}  // namespace
}  // namespace smp::montecarlo
