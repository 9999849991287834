// montecarlo::merge_shards: a tiny sweep's trials run as three shards (run_trials with a
// TrialShard, written as `smp sweep --shard` writes them) merge to what the whole run writes; and
// what the merge refuses, each with its message: a folder that is no shard's, a shard of another
// seed, a missing shard, one given twice, an interrupted one, rows that are not the shard's or
// were edited, and a shard's folder as the output.
#include "smp/montecarlo/sweep_merge.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <optional>

#include "smp/montecarlo/results_rows.h"
#include "smp/montecarlo/results_table.h"
#include "smp/montecarlo/shard_output.h"
#include "smp/montecarlo/trial_runner.h"
#include "sweep_test_folders.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;

// s, simulated, per trial: the DE-9 skill finds the edge in it (a transition for states.dot).
constexpr double kMaxTime = 1.5;

// Runs the sweep file's trials (only the shard's, when given) as `smp sweep` does, from one
// snapshot of its files, and writes their outputs into `out` as if they took `wall_time_s`.
void run_sweep_into(const fs::path& file, std::optional<TrialShard> shard, const fs::path& out,
                    double wall_time_s) {
  files::FileSnapshot snapshot;
  const SweepLoad l = load_sweep_file(file.string(), &snapshot);
  ASSERT_TRUE(l.sweep) << l.diagnostics.text();
  const TrialLoad first = load_trial(*l.sweep, 0, &snapshot);
  ASSERT_TRUE(first.trial) << (first.error ? first.error->text() : "");
  TrialRunOptions run;
  run.files = &snapshot;
  if (shard) run.shard = *shard;
  const TrialRun ran = run_trials(*l.sweep, run);
  ASSERT_FALSE(ran.refused);
  SweepOutputOptions o;
  o.timing = {wall_time_s, 1};
  o.world_path = first.trial->world_path;
  o.skill = &first.trial->skill;
  o.shard = shard;
  o.snapshot = &snapshot;
  write_sweep_outputs(*l.sweep, ran.results, o, out.string());
}

// summary.json without its three wall-clock fields (which a merge does not reproduce).
json::Json without_wall_clock(const std::string& summary) {
  json::Json j = json::Json::parse(summary);
  for (const char* field : {"jobs", "wall_time_s", "trials_per_minute"}) j.erase(field);
  return j;
}

// The tiny sweep (4 trials of kMaxTime) run as shards 1/3 (trials 0, 3), 2/3 (1) and 3/3 (2).
class SweepMerge : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new fs::path(test::fresh_folder("sweep_merge_test"));
    test::write_text_file(*folder_ / "tiny.yaml", test::tiny_sweep_text(40, kMaxTime));
    for (std::size_t k = 0; k < 3; ++k)
      run_sweep_into(*folder_ / "tiny.yaml", TrialShard{k, 3}, shard(k), 1.0 + k);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*folder_);
    delete folder_;
  }
  static fs::path shard(std::size_t k) { return *folder_ / fmt::format("s{}", k + 1); }
  static std::string shard_folder(std::size_t k) { return shard(k).string(); }

  // What merge_shards refuses the folders with, into OUT; "" when it merges them.
  static std::string refusal(const std::vector<std::string>& folders) {
    const fs::path out = *folder_ / "out";
    try {
      merge_shards(folders, out.string());
    } catch (const MergeRefused& e) {
      EXPECT_FALSE(fs::exists(out));  // nothing written
      return e.what();
    }
    return "";
  }

  static fs::path* folder_;
};
fs::path* SweepMerge::folder_ = nullptr;

TEST_F(SweepMerge, TheShardsMergeToTheWholeRun) {
  const fs::path whole = *folder_ / "whole";
  run_sweep_into(*folder_ / "tiny.yaml", std::nullopt, whole, 5.0);
  const MergedSweep merged = merge_shards({shard_folder(2), shard_folder(0), shard_folder(1)},
                                          (*folder_ / "merged").string());
  EXPECT_EQ(merged.shards, 3u);
  ASSERT_EQ(merged.results.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(merged.results[i].values.index, i);
  EXPECT_EQ(merged.results_csv, test::text_of_file(whole / "results.csv"));
  EXPECT_EQ(merged.timing.jobs, 3);           // the shards' threads added
  EXPECT_EQ(merged.timing.wall_time_s, 3.0);  // the longest shard's
  EXPECT_EQ(merged.transitions.trials, 4u);
  EXPECT_FALSE(merged.transitions.taken.empty());  // so that states.dot's counts say something

  // Written as `smp sweep merge` writes it: the whole run's files.
  const fs::path out = *folder_ / "merged";
  const TrialLoad first = load_trial(merged.sweep, 0);
  ASSERT_TRUE(first.trial);
  write_sweep_outputs(merged.sweep, merged.results, merged_outputs(merged, &first.trial->skill),
                      out.string());
  EXPECT_EQ(test::text_of_file(out / "results.csv"), test::text_of_file(whole / "results.csv"));
  EXPECT_EQ(test::text_of_file(out / "states.dot"), test::text_of_file(whole / "states.dot"));
  const std::string summary = test::text_of_file(out / "summary.json");
  EXPECT_EQ(without_wall_clock(summary),
            without_wall_clock(test::text_of_file(whole / "summary.json")));
  EXPECT_EQ(json::Json::parse(summary)["jobs"], 3);
  EXPECT_FALSE(fs::exists(out / "shard.json"));
}

TEST_F(SweepMerge, RefusesAFolderThatIsNoShards) {
  const fs::path none = *folder_ / "none";
  EXPECT_EQ(refusal({shard_folder(0), none.string()}),
            fmt::format("no folder {}: name a shard's output folder", none.string()));
  const fs::path empty = test::fresh_folder("sweep_merge_test_empty");
  EXPECT_EQ(
      refusal({shard_folder(0), empty.string()}),
      fmt::format("{} has no shard.json: not the output of smp sweep --shard", empty.string()));
  fs::remove_all(empty);
}

TEST_F(SweepMerge, RefusesAShardOfAnotherSeed) {
  test::write_text_file(*folder_ / "seeded.yaml", test::tiny_sweep_text(41, kMaxTime));
  const fs::path seeded = *folder_ / "seeded";
  run_sweep_into(*folder_ / "seeded.yaml", TrialShard{2, 3}, seeded, 1.0);
  EXPECT_EQ(refusal({shard_folder(0), shard_folder(1), seeded.string()}),
            fmt::format("shards of different seeds: {} has seed 40, {} has seed 41",
                        shard_folder(0), seeded.string()));
}

TEST_F(SweepMerge, RefusesAMissingShard) {
  EXPECT_EQ(refusal({shard_folder(0), shard_folder(2)}),
            "missing shard 2/3 (trials 1): give every shard's output folder");
  EXPECT_EQ(refusal({shard_folder(2)}),
            "missing shards 1/3 (trials 0, 3), 2/3 (trials 1): give every shard's output folder");
}

TEST_F(SweepMerge, RefusesAShardGivenTwice) {
  EXPECT_EQ(refusal({shard_folder(0), shard_folder(1), shard_folder(0), shard_folder(2)}),
            fmt::format("shard 1/3 given twice (overlapping shards): {} and {}", shard_folder(0),
                        shard_folder(0)));
}

TEST_F(SweepMerge, RefusesAnInterruptedShard) {
  const fs::path interrupted = *folder_ / "interrupted";
  fs::copy(shard(0), interrupted);
  json::Json manifest = json::Json::parse(test::text_of_file(interrupted / "shard.json"));
  manifest["trials_run"] = 1;  // of its 2
  test::write_text_file(interrupted / "shard.json", json::text(manifest));
  EXPECT_EQ(refusal({interrupted.string(), shard_folder(1), shard_folder(2)}),
            fmt::format("{}: shard 1/3 ran 1 of its 2 trials (interrupted): run it again",
                        interrupted.string()));
}

TEST_F(SweepMerge, RefusesAResultsCsvRowThatIsNotItsShards) {
  const fs::path rows = *folder_ / "rows";
  fs::copy(shard(2), rows);
  fs::copy_file(shard(1) / "results.csv", rows / "results.csv",
                fs::copy_options::overwrite_existing);  // trial 1's row in shard 3/3's folder
  EXPECT_EQ(
      refusal({shard_folder(0), shard_folder(1), rows.string()}),
      fmt::format("{} holds trials 1, shard 3/3 is trials 2", (rows / "results.csv").string()));
}

// A duplicated row printed two identical trial lists without saying which row repeats.
TEST_F(SweepMerge, RefusesARepeatedRowNamingBothLines) {
  const fs::path repeated = *folder_ / "repeated";
  fs::copy(shard(2), repeated);
  std::string csv = test::text_of_file(repeated / "results.csv");
  const std::size_t row = csv.find('\n') + 1;  // the first row, written twice
  csv += csv.substr(row, csv.find('\n', row) + 1 - row);
  test::write_text_file(repeated / "results.csv", csv);
  EXPECT_EQ(refusal({shard_folder(0), shard_folder(1), repeated.string()}),
            fmt::format("{}:3: trial 2 again (its row is also at line 2)",
                        (repeated / "results.csv").string()));
}

TEST_F(SweepMerge, RefusesAResultsCsvEditedByHand) {
  const fs::path edited = *folder_ / "edited";
  fs::copy(shard(2), edited);
  std::string csv = test::text_of_file(edited / "results.csv");
  const std::size_t row = csv.find("\n2,");  // trial 2's row: its trial cell quoted
  ASSERT_NE(row, std::string::npos) << csv;
  csv.replace(row, 3, "\n\"2\",");
  test::write_text_file(edited / "results.csv", csv);
  EXPECT_EQ(refusal({shard_folder(0), shard_folder(1), edited.string()}),
            fmt::format("{}: its rows do not write back to the same bytes (edited by hand?)",
                        (edited / "results.csv").string()));
}

// A result or a peak force edited by hand reads back as well as the original: the shard's
// digest of its rows tells them apart (it merged as "1/6 succeeded" with exit 0).
TEST_F(SweepMerge, RefusesAResultOrAPeakForceEditedByHand) {
  for (const char* column : {"result", "peak_force_n"}) {
    const fs::path edited = *folder_ / (std::string("edited_") + column);
    fs::copy(shard(1), edited);
    const ResultsTable t =
        parse_results_csv(test::text_of_file(edited / "results.csv"), "results.csv");
    std::vector<std::vector<std::string>> rows = t.rows;
    std::vector<std::string>& row = rows[0];
    const auto cell = [&](const char* c) -> std::string& {
      return row[static_cast<std::size_t>(t.index(c))];
    };
    if (column == std::string("result")) {  // the other way, its goal cell to match
      const bool success = cell("result") == "success";
      cell("result") = success ? "failure" : "success";
      cell("goal") =
          success ? (cell("seated") == "1" ? "fn" : "tn") : (cell("seated") == "1" ? "tp" : "fp");
    } else {
      cell(column) = "1.5";
    }
    std::string csv = csv_line(t.columns);
    for (const auto& r : rows) csv += csv_line(r);
    test::write_text_file(edited / "results.csv", csv);
    EXPECT_NE(refusal({shard_folder(0), edited.string(), shard_folder(2)})
                  .find("is not the results.csv its shard.json records"),
              std::string::npos)
        << column;
  }
}

// A merge into a tune's folder overwrote its summary.json.
TEST_F(SweepMerge, RefusesToMergeIntoAnotherCommandsFolder) {
  const fs::path tune = *folder_ / "a_tune";
  fs::create_directories(tune);
  test::write_text_file(tune / "tune.csv", "evaluation,fitness\n");
  test::write_text_file(tune / "summary.json", "{\"tune\": \"t\"}\n");
  try {
    merge_shards({shard_folder(0), shard_folder(1), shard_folder(2)}, tune.string());
    FAIL() << "merged into a tune's folder";
  } catch (const MergeRefused& e) {
    EXPECT_EQ(std::string(e.what()),
              fmt::format("{} holds tune.csv, a tune's (smp tune) output: merge into a folder of "
                          "its own",
                          tune.string()));
  }
  EXPECT_EQ(test::text_of_file(tune / "summary.json"), "{\"tune\": \"t\"}\n");
}

TEST_F(SweepMerge, RefusesToMergeIntoAShardsFolder) {
  EXPECT_THROW(
      {
        try {
          merge_shards({shard_folder(0), shard_folder(1), shard_folder(2)}, shard_folder(1));
        } catch (const MergeRefused& e) {
          EXPECT_EQ(std::string(e.what()),
                    fmt::format("{} is the shard {}'s folder: merge into another", shard_folder(1),
                                shard_folder(1)));
          throw;
        }
      },
      MergeRefused);
}

}  // namespace
}  // namespace smp::montecarlo
