// montecarlo::ShardManifest: shard.json written and read back, its refusals, and the digests of
// the texts the sweep read when it started, not of the files as they are now.
#include "smp/montecarlo/shard_manifest.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "smp/montecarlo/build_id.h"
#include "smp/montecarlo/file_digest.h"
#include "smp/montecarlo/shard_output.h"
#include "smp/montecarlo/trial_runner.h"
#include "sweep_test_folders.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;

ShardManifest every_field_set() {
  ShardManifest m;
  m.file = "sweeps/x.yaml";
  m.sweep_text = "sweep: x\n# \"quoted\", a tab\t, \xc2\xb5m\n";
  m.file_sha256 = sha256_hex(m.sweep_text);
  m.skill = "skills/x.yaml";
  m.skill_sha256 = sha256_hex("skill");
  m.world = "worlds/x.yaml";
  m.world_sha256 = sha256_hex("world");
  m.seed = 18'446'744'073'709'551'000u;  // beyond a double's exact integers
  m.trials = 7;
  m.grid_points = 3;
  m.total_trials = 21;
  m.build = "0.1.0+0123456789abcdef";
  m.shard = {2, 4};
  m.trials_run = 5;
  m.jobs = 3;
  m.wall_time_s = 12.345678901234567;
  m.transitions.taken[{"approach", "edge", "edge.contact"}] = 5;
  m.transitions.taken[{"edge", "timed_out", "find_edge/timeout.timeout"}] = 2;
  m.transitions.trials = 5;
  return m;
}

TEST(ShardManifest, ReadsBackWhatItWrote) {
  const ShardManifest m = every_field_set();
  const json::Json written = manifest_json(m);
  EXPECT_EQ(written["shard"]["index"], 3);  // 1-based in the file: shard 3/4
  EXPECT_EQ(written["shard"]["holds"], "trials i with i % 4 == 2");
  const ShardManifest r = manifest_of(json::Json::parse(json::text(written)), "shard.json");
  EXPECT_EQ(r.file, m.file);
  EXPECT_EQ(r.file_sha256, m.file_sha256);
  EXPECT_EQ(r.sweep_text, m.sweep_text);
  EXPECT_EQ(r.skill, m.skill);
  EXPECT_EQ(r.skill_sha256, m.skill_sha256);
  EXPECT_EQ(r.world, m.world);
  EXPECT_EQ(r.world_sha256, m.world_sha256);
  EXPECT_EQ(r.seed, m.seed);
  EXPECT_EQ(r.trials, m.trials);
  EXPECT_EQ(r.grid_points, m.grid_points);
  EXPECT_EQ(r.total_trials, m.total_trials);
  EXPECT_EQ(r.build, m.build);
  EXPECT_EQ(r.shard.index, m.shard.index);
  EXPECT_EQ(r.shard.count, m.shard.count);
  EXPECT_EQ(r.trials_run, m.trials_run);
  EXPECT_EQ(r.jobs, m.jobs);
  EXPECT_EQ(r.wall_time_s, m.wall_time_s);  // bit for bit
  EXPECT_EQ(r.transitions.taken, m.transitions.taken);
  EXPECT_EQ(r.transitions.trials, m.trials_run);
  EXPECT_EQ(json::text(manifest_json(r)), json::text(written));
}

// What manifest_of throws for `j`, "" if it reads.
std::string manifest_error(const json::Json& j) {
  try {
    manifest_of(j, "runs/a/shard.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ShardManifest, NamesAMissingFieldAWrongTypeAndAShardOutsideItsSplit) {
  json::Json j = manifest_json(every_field_set());
  ASSERT_EQ(manifest_error(j), "");
  json::Json no_seed = j;
  no_seed.erase("seed");
  EXPECT_EQ(manifest_error(no_seed), "runs/a/shard.json: no \"seed\"");
  json::Json no_count = j;
  no_count["shard"].erase("count");
  EXPECT_EQ(manifest_error(no_count), "runs/a/shard.json: no \"count\"");
  json::Json zeroth = j;
  zeroth["shard"]["index"] = 0;
  EXPECT_EQ(manifest_error(zeroth), "runs/a/shard.json: shard 0/4 is not K/N with 1 <= K <= N");
  json::Json text_seed = j;
  text_seed["seed"] = "five hundred";
  const std::string wrong = manifest_error(text_seed);
  EXPECT_EQ(wrong.rfind("runs/a/shard.json: ", 0), 0u) << wrong;
  EXPECT_NE(wrong.find("string"), std::string::npos) << wrong;
  EXPECT_EQ(manifest_error(json::Json::array()), "runs/a/shard.json: no \"shard\"");
}

TEST(ShardManifest, RecordsTheTextsTheSweepReadNotTheFilesAsTheyAreNow) {
  const fs::path folder = test::fresh_folder("shard_manifest_test");
  const fs::path file = folder / "tiny.yaml";
  const std::string read_text = test::tiny_sweep_text(40, 0.5);
  test::write_text_file(file, read_text);
  files::FileSnapshot snapshot;
  const SweepLoad l = load_sweep_file(file.string(), &snapshot);
  ASSERT_TRUE(l.sweep) << l.diagnostics.text();
  const TrialLoad first = load_trial(*l.sweep, 0, &snapshot);  // reads the skill and world
  ASSERT_TRUE(first.trial) << (first.error ? first.error->text() : "");
  test::write_text_file(file, test::tiny_sweep_text(41, 0.5));  // edited since
  std::vector<TrialResult> results(1);
  results[0].values = sample_trial(*l.sweep, 1);

  const ShardManifest m = shard_manifest(*l.sweep, snapshot, first.trial->world_path,
                                         TrialShard{1, 3}, results, SweepTiming{2.5, 2});
  EXPECT_EQ(m.sweep_text, read_text);
  EXPECT_EQ(m.file_sha256, sha256_hex(read_text));
  EXPECT_NE(m.file_sha256, file_sha256(file.string()).value());
  EXPECT_EQ(m.file, file.string());
  EXPECT_EQ(m.skill, l.sweep->skill);
  EXPECT_EQ(m.skill_sha256, file_sha256(l.sweep->skill).value());  // unchanged on disk
  EXPECT_EQ(m.world, first.trial->world_path);
  EXPECT_EQ(m.world_sha256, file_sha256(first.trial->world_path).value());
  EXPECT_EQ(m.seed, 40u);
  EXPECT_EQ(m.trials, 2);
  EXPECT_EQ(m.grid_points, 2u);
  EXPECT_EQ(m.total_trials, 4u);
  EXPECT_EQ(m.build, build_id());
  EXPECT_EQ(m.shard.index, 1u);
  EXPECT_EQ(m.shard.count, 3u);
  EXPECT_EQ(m.trials_run, 1u);
  EXPECT_EQ(m.jobs, 2);
  EXPECT_EQ(m.wall_time_s, 2.5);
  // A file the sweep never read has no digest.
  EXPECT_EQ(shard_manifest(*l.sweep, snapshot, "worlds/never_read.yaml", TrialShard{1, 3}, results,
                           SweepTiming{})
                .world_sha256,
            "");
  fs::remove_all(folder);
}

// A number past a double's range is not JSON a shard wrote: refused as the merge refuses any
// shard.json it cannot read, naming the file (nlohmann's out_of_range escaped as a bare
// "[json.exception.out_of_range.406] number overflow parsing '1e999'"; found by
// fuzz/shard_manifest_fuzz.cc).
TEST(ShardManifest, ANumberPastADoublesRangeIsRefusedAsNotJson) {
  const fs::path dir = fs::path(::testing::TempDir()) / "shard_manifest_overflow";
  fs::create_directories(dir);
  std::ofstream(dir / "shard.json") << "{\"seed\": 1e999}\n";
  try {
    (void)read_shard_output(dir.string());
    FAIL() << "a shard.json with 1e999 was read";
  } catch (const MergeRefused& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "shard.json").string() + ": not JSON: ", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace smp::montecarlo
