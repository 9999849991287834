// A run's video from its trace: as many frames as the run's time at the frame rate, the video
// as long as the run, every frame a picture (not blank: its grey levels spread), the cell seen
// moving; and the errors of a trace that cannot be drawn.
#include "smp/render/trace_video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "smp/sim/cell_run.h"
#include "smp/sim/run_files.h"
#include "smp/sim/truth_columns.h"
#include "smp/trace/trace_header.h"
#include "smp/trace/trace_recorder.h"
#include "video_support.h"

namespace smp::render {
namespace {

namespace fs = std::filesystem;

// A trace of the DE-9 skill's first `seconds` in the cell, as `smp run` writes it.
std::string record_run(const fs::path& dir, double seconds) {
  fs::create_directories(dir);
  const std::string skill = SMP_SOURCE_DIR "/skills/dconnector_9pin.yaml";
  const std::string world = SMP_SOURCE_DIR "/worlds/dconnector_9pin.yaml";
  sim::RunFiles files = sim::load_run_files(skill, world, {});
  EXPECT_TRUE(files.ok());
  sim::CellRun run(std::move(*files.skill.skill), *files.world->world);
  sim::TruthColumns truth;
  TraceRecorder::Options options;
  options.header = rerun_header({skill, world, files.world->world->seed, {}, seconds});
  const std::string path = (dir / "trace.csv").string();
  TraceRecorder recorder(path, run.skill(), truth.columns(), std::move(options));
  run.run(seconds, [&](const ControlCycle& c, const sim::Cell& cell) {
    truth.update(cell);
    recorder.record(c);
  });
  recorder.stop();
  return path;
}

class TraceVideo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each test of the suite in its own, at once.
    dir_ =
        new fs::path(fs::path(::testing::TempDir()) / ("trace_video_" + std::to_string(getpid())));
    fs::remove_all(*dir_);
    trace_ = new Trace(read_trace(record_run(*dir_, 1.5)));
  }
  static void TearDownTestSuite() {
    delete trace_;
    delete dir_;
  }
  static fs::path* dir_;
  static Trace* trace_;
};
fs::path* TraceVideo::dir_ = nullptr;
Trace* TraceVideo::trace_ = nullptr;

TEST_F(TraceVideo, HasAFrameForEveryStepOfTheRunAndEveryFrameIsAPictureOfTheCellMoving) {
  const sim::WorldLoad world = sim::world_of_trace(*trace_);
  ASSERT_TRUE(world.world) << (world.diagnostics.all().empty()
                                   ? ""
                                   : world.diagnostics.all().front().text());
  VideoOptions o;
  o.format.width = 320;
  o.format.height = 240;
  o.format.fps = 20;
  const std::string mp4 = (*dir_ / "run.mp4").string();
  std::int64_t calls = 0;
  const VideoReport r = render_trace_video(*trace_, *world.world, mp4, o, "caption",
                                           [&](std::int64_t, std::int64_t) { ++calls; });
  const double t_end = trace_->column("t").back();  // s
  EXPECT_GT(t_end, 0.5);
  EXPECT_EQ(r.trace_duration_s, t_end);
  EXPECT_EQ(r.frames, frame_count(t_end, 20));
  EXPECT_EQ(r.frames, static_cast<std::int64_t>(std::floor(t_end * 20 + 1e-9)) + 1);
  EXPECT_EQ(calls, r.frames);
  EXPECT_NEAR(r.duration_s, t_end, 1.0 / 20 + 1e-9);

  const test::Probe p = test::probe(mp4);
  EXPECT_EQ(p.frames, r.frames);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 240);
  EXPECT_NEAR(p.duration, r.duration_s, 1.0 / 20 + 1e-9);

  const auto frames = test::grey_frames(mp4, 320, 240);
  ASSERT_EQ(static_cast<std::int64_t>(frames.size()), r.frames);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const test::PixelStats s = test::stats(frames[k], 320, 240);
    EXPECT_GT(s.mean, 20.0) << "frame " << k << " is nearly black";
    EXPECT_LT(s.mean, 235.0) << "frame " << k << " is nearly white";
    EXPECT_GT(s.stddev, 15.0) << "frame " << k << " is nearly uniform";
  }
  // The scene (the middle of the frame, away from the text and the inset plot) changes: the
  // skill moves the part in its first second.
  EXPECT_GT(test::difference(frames.front(), frames.back(), 320, 240, 0.25, 0.55, 0.15, 0.55), 1.0);
}

TEST_F(TraceVideo, ATraceWithoutThePosesIsRefusedSayingWhatIsMissing) {
  const Trace t = parse_trace("seq,t,state\n0,0.000000,a\n", "old.csv");
  try {
    check_video_columns(t);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("old.csv: a video needs the poses the trace lacks: no column x, y, z, "
                     "robot.qw"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("truth.qz"), std::string::npos) << m;
  }
  const sim::WorldLoad world = sim::world_of_trace(t);
  EXPECT_FALSE(world.world);
  ASSERT_FALSE(world.diagnostics.all().empty());
  EXPECT_NE(world.diagnostics.all().front().text().find("stores no world file"), std::string::npos);
}

// A last time of 1e6 s started 3e7 frames; 1e18, NaN or a negative time wrote an empty video
// and exited 0. Each is refused before a frame is drawn, at its row.
TEST_F(TraceVideo, TimesThatCannotBeShownAreRefusedAtTheirRow) {
  const auto refusal = [&](double last, int fps = 30) {
    Trace t = *trace_;
    t.values[static_cast<std::size_t>(t.index("t"))].back() = last;
    try {
      check_video_times(t, fps);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(refusal(1.5), "");
  const std::string line = std::to_string(trace_->row_lines.back());
  for (const double bad : {std::nan(""), -1.0, 0.5, std::numeric_limits<double>::infinity()}) {
    const std::string m = refusal(bad);
    EXPECT_NE(m.find(":" + line + ": t = "), std::string::npos) << bad << ": " << m;
    EXPECT_NE(m.find("is not a time a video can show"), std::string::npos) << m;
  }
  const std::string long_run = refusal(1e6);
  EXPECT_NE(long_run.find("would have 30000001 frames, more than the 108000"), std::string::npos)
      << long_run;
  EXPECT_NE(refusal(1e18).find("more than the 108000"), std::string::npos);
  EXPECT_EQ(refusal(3599.9), "");  // an hour at 30 fps is the most
}

TEST_F(TraceVideo, TheWorldOfATraceIsTheRecordedWorldWithItsSets) {
  Trace t = *trace_;
  t.header.push_back("set: start.position_error.x=1.5 mm");
  t.header.push_back("set: goal_threshold=0.9");  // a skill parameter: not the world's
  const sim::WorldLoad world = sim::world_of_trace(t);
  ASSERT_TRUE(world.world);
  EXPECT_DOUBLE_EQ(world.world->start.position_error.x(), 1.5e-3);
}

}  // namespace
}  // namespace smp::render
