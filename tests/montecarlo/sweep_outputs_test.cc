// montecarlo::write_sweep_outputs and write_sweep_figures: what a sweep's folder holds, a
// shard's and a merge's, from results made up here (no trial runs).
#include "smp/montecarlo/sweep_outputs.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "smp/montecarlo/shard_manifest.h"
#include "smp/montecarlo/trial_runner.h"
#include "smp/primitives/event.h"
#include "sweep_test_folders.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;

// The tiny sweep, read from its file into a snapshot as `smp sweep` reads it, and trial 0.
class SweepOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = test::fresh_folder("sweep_outputs_test");
    test::write_text_file(folder_ / "tiny.yaml", test::tiny_sweep_text(40, 0.5));
    SweepLoad l = load_sweep_file((folder_ / "tiny.yaml").string(), &snapshot_);
    ASSERT_TRUE(l.sweep) << l.diagnostics.text();
    sweep_ = *l.sweep;
    first_ = load_trial(sweep_, 0, &snapshot_);
    ASSERT_TRUE(first_.trial) << (first_.error ? first_.error->text() : "");
  }
  void TearDown() override { fs::remove_all(folder_); }

  // The shard's trials, each a failure that timed out in the skill's first state.
  std::vector<TrialResult> results_of(const TrialShard& shard) const {
    std::vector<TrialResult> results;
    for (std::size_t k = 0; k < shard.trials(sweep_.total_trials()); ++k) {
      TrialResult r;
      r.values = sample_trial(sweep_, shard.trial(k));
      r.summary.result = "failure";
      r.summary.final_state = "timed_out";
      r.summary.seed = r.values.seed;
      r.summary.sim_time_s = 0.5;
      r.summary.peak_force_n = 1.0 + static_cast<double>(k);
      results.push_back(r);
    }
    return results;
  }

  fs::path folder_;
  files::FileSnapshot snapshot_;
  SweepDefinition sweep_;
  TrialLoad first_;
};

TEST_F(SweepOutputs, AShardsFolderHasItsManifestBesideItsResults) {
  const TrialShard shard{1, 3};
  const std::vector<TrialResult> results = results_of(shard);
  SweepOutputOptions o;
  o.timing = {1.5, 2};
  o.world_path = first_.trial->world_path;
  o.skill = &first_.trial->skill;
  o.shard = shard;
  o.snapshot = &snapshot_;
  const fs::path out = folder_ / "shard" / "2";  // created
  const std::string dot = write_sweep_outputs(sweep_, results, o, out.string());
  EXPECT_EQ(test::text_of_file(out / "results.csv"),
            results_csv(sweep_, results, first_.trial->world_path));
  EXPECT_EQ(test::text_of_file(out / "summary.json"), summary_json(sweep_, results, o.timing));
  const report::TransitionCounts counts = transition_counts(results);
  EXPECT_EQ(dot, report::skill_dot(first_.trial->skill, &counts));
  EXPECT_EQ(test::text_of_file(out / "states.dot"), dot);
  const std::string manifest_text = test::text_of_file(out / "shard.json");
  const ShardManifest m = manifest_of(json::Json::parse(manifest_text), "shard.json");
  EXPECT_EQ(manifest_text, json::text(manifest_json(shard_manifest(sweep_, snapshot_, o.world_path,
                                                                   shard, results, o.timing))));
  EXPECT_EQ(m.shard.index, 1u);
  EXPECT_EQ(m.shard.count, 3u);
  EXPECT_EQ(m.trials_run, results.size());
  EXPECT_EQ(m.jobs, 2);
  EXPECT_EQ(m.wall_time_s, 1.5);
}

TEST_F(SweepOutputs, AWholeRunHasNoManifestAndNoStatesDotWithoutItsSkill) {
  const std::vector<TrialResult> results = results_of(TrialShard{});
  SweepOutputOptions o;
  o.world_path = first_.trial->world_path;
  const fs::path out = folder_ / "whole";
  EXPECT_EQ(write_sweep_outputs(sweep_, results, o, out.string()), "");
  EXPECT_TRUE(fs::is_regular_file(out / "results.csv"));
  EXPECT_TRUE(fs::is_regular_file(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "shard.json"));
  EXPECT_FALSE(fs::exists(out / "states.dot"));
}

TEST_F(SweepOutputs, AMergeIsWrittenWithItsRowsAndCountsAsGiven) {
  const std::vector<TrialResult> results = results_of(TrialShard{});
  SweepOutputOptions o;
  o.skill = &first_.trial->skill;
  o.results_csv = "trial,seed\n0,40\n";  // the shards' rows, whatever results_csv would write
  // Three trials took the initial state's first transition (which these results did not).
  const skill::SkillDefinition& skill = first_.trial->skill;
  const skill::StateDef& initial = skill.states[skill.initial];
  ASSERT_FALSE(initial.transitions.empty());
  const skill::TransitionDef& t = initial.transitions.front();
  report::TransitionCounts counts;
  counts.taken[{initial.name, skill.states[t.target].name,
                fmt::format("{}.{}", skill.instances[t.instance].name, event_name(t.event))}] = 3;
  counts.trials = results.size();
  o.transitions = counts;
  const fs::path out = folder_ / "merged";
  const std::string dot = write_sweep_outputs(sweep_, results, o, out.string());
  EXPECT_EQ(test::text_of_file(out / "results.csv"), "trial,seed\n0,40\n");
  EXPECT_EQ(dot, report::skill_dot(first_.trial->skill, &counts));
  const report::TransitionCounts none = transition_counts(results);
  EXPECT_NE(dot, report::skill_dot(first_.trial->skill, &none));
}

TEST_F(SweepOutputs, AShardWithoutItsSnapshotIsRefusedBeforeAnythingIsWritten) {
  SweepOutputOptions o;
  o.shard = TrialShard{0, 2};
  const fs::path out = folder_ / "refused";
  EXPECT_THROW(write_sweep_outputs(sweep_, results_of(*o.shard), o, out.string()),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SweepOutputs, NoFigureIsDrawnWithoutResults) {
  const fs::path out = folder_ / "empty";
  fs::create_directories(out);
  EXPECT_TRUE(write_sweep_figures(sweep_, {}, "digraph {}", out.string()).empty());
  EXPECT_TRUE(fs::is_empty(out));
}

}  // namespace
}  // namespace smp::montecarlo
