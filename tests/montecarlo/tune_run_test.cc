// A whole tune on a fast skill (tests/tune_files/fast_peg.yaml: a guarded move down a hole's
// axis, its time goal_travel / approach_speed until the landing passes max_force): the search
// finds a faster skill that keeps its success, the same for -j 1 and -j 2, resumed after a
// stop the same as uninterrupted, its best.yaml loads with the comments kept, and an
// infeasible constraint is reported as such.
#include "smp/montecarlo/tune_run.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "smp/skill/loader.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;

const std::string kFile = std::string(SMP_SOURCE_DIR) + "/tests/tune_files/fast_peg_tune.yaml";

// Start at 20 mm/s, 5 per generation, 11 evaluations: the start and 2 generations.
TuneDefinition tune_of() {
  const TuneLoad l = load_tune_file(kFile);
  EXPECT_TRUE(l.tune) << l.diagnostics.text();
  return *l.tune;
}

fs::path folder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / fmt::format("smp_tune_{}_{}", ::getpid(), name);
  fs::remove_all(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TuneOutcome run(const TuneDefinition& t, const fs::path& out, int jobs,
                const std::string& resume = "", const volatile std::sig_atomic_t* stop = nullptr,
                std::function<void(const TuneProgress&)> on_generation = {}) {
  TuneRunOptions o;
  o.jobs = jobs;
  o.out = out.string();
  o.resume = resume;
  o.stop = stop;
  o.figures = false;
  o.on_generation = std::move(on_generation);
  return run_tune(t, o);
}

class TuneRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tune_ = new TuneDefinition(tune_of());
    one_ = folder("j1");
    whole_ = new TuneOutcome(run(*tune_, one_, 1));
  }
  static void TearDownTestSuite() {
    delete whole_;
    delete tune_;
  }
  static TuneDefinition* tune_;
  static TuneOutcome* whole_;  // -j 1, uninterrupted
  static fs::path one_;
};
TuneDefinition* TuneRun::tune_ = nullptr;
TuneOutcome* TuneRun::whole_ = nullptr;
fs::path TuneRun::one_;

TEST_F(TuneRun, FindsAFasterSkillThatKeepsItsSuccessAndWritesItAsASkillFile) {
  const TuneOutcome& r = *whole_;
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_FALSE(r.refused) << r.refused->text();
  ASSERT_TRUE(r.summary.best);
  EXPECT_FALSE(r.stopped);
  EXPECT_TRUE(r.feasible);
  const EvaluationRecord& start = r.evaluations.front();
  const EvaluationRecord& best = r.evaluations[*r.summary.best];
  const CandidateScore s0 = CandidateScore::from(start.result.measures, start.result.fitness);
  const CandidateScore b = CandidateScore::from(best.result.measures, best.result.fitness);
  // The skill's own 20 mm/s seats every trial in about 12 mm / 20 mm/s = 0.6 s.
  EXPECT_TRUE(s0.feasible);
  EXPECT_NEAR(s0.median_time, 0.6, 0.08);
  EXPECT_EQ(b.successes, b.trials);
  EXPECT_EQ(b.false_goals, 0u);
  // Faster: time is the travel over the speed, so the best is the fastest that still seats.
  const double speed = tune_->search[0].from_unit(best.x[0]);
  EXPECT_GT(speed, 0.020);
  EXPECT_LT(b.median_time, s0.median_time);
  EXPECT_NEAR(b.median_time, 0.012 / speed, 0.25 * 0.012 / speed);
  for (const EvaluationRecord& e : r.evaluations) {  // the best is the fastest feasible one
    if (CandidateScore::from(e.result.measures, e.result.fitness).feasible) {
      EXPECT_GE(e.result.fitness, best.result.fitness);
    }
  }
  // The held-out check ran on its own seeds.
  ASSERT_TRUE(r.summary.held_out);
  EXPECT_EQ(r.summary.held_out->score.trials, 4u);
  EXPECT_GT(r.summary.held_out->wilson.high, r.summary.held_out->wilson.low);

  // best.yaml: the skill file with the best value in place of its own, and it loads.
  const std::string best_text = read(one_ / "best.yaml");
  const std::string own = read(tune_->skill);
  const skill::SkillLoad l = skill::load_skill_text(best_text, (one_ / "best.yaml").string());
  ASSERT_TRUE(l.skill) << l.diagnostics.text();
  const std::string& value = whole_->summary.best_values.texts.at(0);
  EXPECT_NE(best_text.find("  approach_speed: " + value + "  # down the hole's axis\n"),
            std::string::npos)
      << best_text;
  // Everything else byte for byte: the same text with the old value back in.
  std::string back = best_text;
  back.replace(back.find(value), value.size(), "20 mm/s");
  EXPECT_EQ(back, own);
  const std::string csv = read(one_ / "tune.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "generation,index,approach_speed (mm/s),trials,successes,false_goals,errors,"
            "median_time_s,p95_time_s,peak_force_n,objective_s,feasible,fitness,key");
}

TEST_F(TuneRun, GivesTheSameResultForAnyJobs) {
  const fs::path two = folder("j2");
  const TuneOutcome r = run(*tune_, two, 2);
  ASSERT_TRUE(r.summary.best);
  EXPECT_EQ(*r.summary.best, *whole_->summary.best);
  EXPECT_EQ(read(two / "tune.csv"), read(one_ / "tune.csv"));
  EXPECT_EQ(read(two / "best.yaml"), read(one_ / "best.yaml"));
  fs::remove_all(two);
}

TEST_F(TuneRun, ResumedAfterAStopReachesTheUninterruptedResultAndRefusesAnotherSearch) {
  const fs::path dir = folder("resume");
  volatile std::sig_atomic_t stop = 0;
  const TuneOutcome first = run(*tune_, dir, 2, "", &stop, [&](const TuneProgress& p) {
    if (p.generation == 1) stop = 1;  // as Ctrl-C would, after the first generation
  });
  EXPECT_TRUE(first.stopped);
  EXPECT_FALSE(first.summary.best);
  EXPECT_LT(first.evaluations.size(), whole_->evaluations.size());
  EXPECT_FALSE(fs::exists(dir / "best.yaml"));
  ASSERT_TRUE(fs::exists(dir / "checkpoint.json"));
  const TuneOutcome resumed = run(*tune_, dir, 1, dir.string());
  ASSERT_TRUE(resumed.error.empty()) << resumed.error;
  ASSERT_TRUE(resumed.summary.best);
  EXPECT_EQ(*resumed.summary.best, *whole_->summary.best);
  EXPECT_EQ(read(dir / "tune.csv"), read(one_ / "tune.csv"));
  EXPECT_EQ(read(dir / "best.yaml"), read(one_ / "best.yaml"));
  std::size_t cached = 0;
  for (const EvaluationRecord& e : resumed.evaluations) cached += e.from_cache ? 1 : 0;
  EXPECT_EQ(cached, first.evaluations.size());
  fs::remove_all(dir);

  // The checkpoint of another search (another optimizer seed) is refused: its answers would be
  // another search's.
  TuneDefinition other = *tune_;
  other.optimizer.seed = 4;
  const TuneOutcome refused = run(other, folder("other"), 1, one_.string());
  EXPECT_NE(refused.error.find("its checkpoint is of another search"), std::string::npos)
      << refused.error;
  EXPECT_TRUE(refused.evaluations.empty());
}

// --resume reads its checkpoint.json and tune.csv through the one bounded reader: a symlink to
// /dev/zero (which grew to 23.8 GB before) and a FIFO (which hung, deaf to SIGTERM) are refused
// for what they are, before anything runs.
TEST(TuneResume, ADeviceOrAPipeInTheFolderIsRefusedNotRead) {
  const TuneDefinition t = tune_of();
  const fs::path dir = folder("resume_devices");
  fs::create_directories(dir);
  std::ofstream(dir / "tune.csv") << "";
  fs::create_symlink("/dev/zero", dir / "checkpoint.json");
  const TuneOutcome zero = run(t, folder("resume_out"), 1, dir.string());
  EXPECT_NE(zero.error.find("checkpoint.json: is a character device, not a tune's checkpoint"),
            std::string::npos)
      << zero.error;
  EXPECT_TRUE(zero.evaluations.empty());
  fs::remove(dir / "checkpoint.json");
  std::ofstream(dir / "checkpoint.json") << "{}";
  fs::remove(dir / "tune.csv");
  ASSERT_EQ(::mkfifo((dir / "tune.csv").c_str(), 0600), 0);
  const TuneOutcome fifo = run(t, folder("resume_out"), 1, dir.string());
  EXPECT_NE(fifo.error.find("tune.csv: is a pipe, not a tune.csv"), std::string::npos)
      << fifo.error;
  fs::remove_all(dir);
}

// A tune.csv that is not the one its checkpoint was written with is refused: an edited fitness
// (0.01 made the slowest candidate the best) or one copied from another tune.
TEST_F(TuneRun, AResumeRefusesATuneCsvItsCheckpointWasNotWrittenWith) {
  const fs::path dir = folder("edited");
  fs::create_directories(dir);
  fs::copy_file(one_ / "checkpoint.json", dir / "checkpoint.json");
  std::string csv = read(one_ / "tune.csv");
  const std::size_t row = csv.find('\n') + 1;  // the first evaluation's row
  const std::size_t comma = csv.find(',', row);
  ASSERT_NE(comma, std::string::npos);
  csv.insert(comma + 1, "0");  // a digit more in its second cell
  std::ofstream(dir / "tune.csv") << csv;
  const TuneOutcome edited = run(*tune_, folder("edited_out"), 1, dir.string());
  EXPECT_NE(edited.error.find("tune.csv is not the one its checkpoint.json was written with "
                              "(edited, or copied from another tune)"),
            std::string::npos)
      << edited.error;
  EXPECT_TRUE(edited.evaluations.empty());
  fs::copy_file(one_ / "tune.csv", dir / "tune.csv", fs::copy_options::overwrite_existing);
  std::string old = read(dir / "checkpoint.json");  // an older smp's checkpoint: no tune_csv
  old.replace(old.find("\"tune_csv\""), 10, "\"tune_cs_\"");
  std::ofstream(dir / "checkpoint.json") << old;
  const TuneOutcome older = run(*tune_, folder("edited_out"), 1, dir.string());
  EXPECT_NE(older.error.find("written by an older smp"), std::string::npos) << older.error;
}

TEST(TuneRunInfeasible, ReportsTheBestFoundAsInfeasible) {
  // No trial seats within max_time 0.1 s: 12 mm at the range's top, 100 mm/s, takes 0.135 s.
  TuneDefinition t = tune_of();
  t.training.max_time = 0.1;
  const TuneOutcome r = run(t, folder("infeasible"), 2);
  ASSERT_TRUE(r.summary.best);
  EXPECT_FALSE(r.feasible);
  const EvaluationRecord& b = r.evaluations[*r.summary.best];
  EXPECT_GT(b.result.fitness, t.training.max_time);  // the penalty, above any feasible value
}

}  // namespace
}  // namespace smp::montecarlo
