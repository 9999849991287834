// Load once, run many (montecarlo/trial_runner.h): every shipped sweep's first trials give the
// same results.csv, byte for byte, when the trials share one snapshot of the files and one model
// cache as when each reads its files and compiles its model again (the code before them); and a
// file edited while the sweep runs changes no trial.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "smp/montecarlo/sweep_report.h"
#include "smp/montecarlo/trial_runner.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> shipped_sweeps() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(SMP_SOURCE_DIR) / "sweeps"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The sweep's first `trials`, each cut at `max_time` (s, simulated: long enough for a fast
// skill to finish, a slow one to be well into contact).
std::string results_of(SweepDefinition s, bool reuse, std::size_t trials, double max_time) {
  s.trials = static_cast<int>(trials);
  while (s.total_trials() > trials && s.trials > 1) --s.trials;  // (a grid: its first points)
  s.max_time = std::min(s.max_time, max_time);
  TrialRunOptions o;
  o.reuse = reuse;
  o.jobs = 2;
  const TrialRun run = run_trials(s, o);
  EXPECT_FALSE(run.refused) << (run.refused ? run.refused->text() : "");
  const TrialLoad first = load_trial(s, 0);
  return results_csv(s, run.results, first.trial ? first.trial->world_path : "");
}

class ShippedSweep : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedSweep, SameResultsWithTheFilesReadOnceAndTheModelsKept) {
  const SweepLoad l = load_sweep_file(std::string(SMP_SOURCE_DIR) + "/sweeps/" + GetParam());
  ASSERT_TRUE(l.sweep) << l.diagnostics.text();
  const std::string before = results_of(*l.sweep, false, 3, 4.0);
  const std::string now = results_of(*l.sweep, true, 3, 4.0);
  EXPECT_EQ(now, before);
  EXPECT_GT(std::count(now.begin(), now.end(), '\n'), 3);  // a header and three rows
}

INSTANTIATE_TEST_SUITE_P(Sweeps, ShippedSweep, ::testing::ValuesIn(shipped_sweeps()),
                         [](const auto& info) {
                           std::string n = fs::path(info.param).stem().string();
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(SweepReuse, AWorldFileEditedMidSweepChangesNoTrial) {
  const fs::path dir = fs::temp_directory_path() / "smp_sweep_reuse_test";
  fs::create_directories(dir);
  const fs::path world = dir / "world.yaml";
  fs::copy_file(fs::path(SMP_SOURCE_DIR) / "worlds/dconnector_9pin_fast.yaml", world,
                fs::copy_options::overwrite_existing);
  const SweepLoad l = load_sweep_text(
      "sweep: edited\nskill: " + std::string(SMP_SOURCE_DIR) +
          "/skills/dconnector_9pin_fast.yaml\nworld: world.yaml\ntrials: 4\nseed: 5\n"
          "max_time: 1 s\nparameters:\n  start.position_error.x: {uniform: [-1 mm, 1 mm]}\n",
      (dir / "edited.yaml").string());
  ASSERT_TRUE(l.sweep) << l.diagnostics.text();
  files::FileSnapshot snapshot;
  ASSERT_TRUE(load_trial(*l.sweep, 0, &snapshot).trial);
  {  // edited after the sweep read it: a friction no trial may see
    std::ifstream in(world);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string part = "  kind: dsub\n";
    ASSERT_NE(text.find(part), std::string::npos);
    text.replace(text.find(part), part.size(), part + "  friction: 0.9\n");
    std::ofstream(world) << text;
  }
  TrialRunOptions o;
  o.files = &snapshot;
  const TrialRun kept = run_trials(*l.sweep, o);
  TrialRunOptions fresh;
  fresh.reuse = false;  // reads the edited file
  const TrialRun edited = run_trials(*l.sweep, fresh);
  ASSERT_EQ(kept.results.size(), 4u);
  ASSERT_EQ(edited.results.size(), 4u);
  SweepDefinition original = *l.sweep;
  fs::copy_file(fs::path(SMP_SOURCE_DIR) / "worlds/dconnector_9pin_fast.yaml", world,
                fs::copy_options::overwrite_existing);
  TrialRunOptions again;
  again.reuse = false;
  const TrialRun restored = run_trials(original, again);
  EXPECT_EQ(results_csv(original, kept.results, world.string()),
            results_csv(original, restored.results, world.string()));
  EXPECT_NE(results_csv(original, kept.results, world.string()),
            results_csv(original, edited.results, world.string()));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace smp::montecarlo
