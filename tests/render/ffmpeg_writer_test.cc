// Frames through ffmpeg into an MP4: every frame written is a frame of the file, at its size,
// in its order (a bar that moves frame by frame is found where it was drawn); the file appears
// only when ffmpeg finished well; a missing or failing ffmpeg is an error that says so.
#include "smp/render/ffmpeg_writer.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "video_support.h"

namespace smp::render {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ffmpeg_writer";
  fs::create_directories(dir);
  fs::remove(dir / name);
  return dir / name;
}

// A dark frame with a bright vertical bar 16 px wide at column 16 k, in the first half of the
// rows as stored (bottom-up, as OpenGL gives them): the picture's bottom half once flipped.
std::vector<std::uint8_t> frame_with_bar(int w, int h, int k) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3, 20);
  for (int r = 0; r < h / 2; ++r)
    for (int c = 16 * k; c < 16 * k + 16 && c < w; ++c)
      for (int i = 0; i < 3; ++i) rgb[(static_cast<std::size_t>(r) * w + c) * 3 + i] = 230;
  return rgb;
}

TEST(FfmpegWriter, EveryFrameWrittenIsAFrameOfTheVideoInItsPlace) {
  const fs::path mp4 = scratch("bars.mp4");
  VideoFormat f;
  f.width = 320;
  f.height = 240;
  f.fps = 10;
  constexpr int kFrames = 17;
  {
    FfmpegWriter video(mp4.string(), f);
    for (int k = 0; k < kFrames; ++k) video.write(frame_with_bar(f.width, f.height, k).data());
    EXPECT_FALSE(fs::exists(mp4));  // not before ffmpeg has finished
    video.finish();
    EXPECT_EQ(video.frames(), kFrames);
  }
  ASSERT_TRUE(fs::exists(mp4));
  EXPECT_FALSE(fs::exists(mp4.string() + ".part"));
  const test::Probe p = test::probe(mp4.string());
  EXPECT_EQ(p.frames, kFrames);
  EXPECT_EQ(p.width, f.width);
  EXPECT_EQ(p.height, f.height);
  EXPECT_NEAR(p.duration, kFrames / 10.0, 0.1 + 1e-9);
  const auto frames = test::grey_frames(mp4.string(), f.width, f.height);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kFrames));
  for (int k = 0; k < kFrames; ++k) {
    const double bar_left = (16.0 * k + 3) / f.width, bar_right = (16.0 * k + 13) / f.width;
    // Flipped: the bar is in the picture's bottom half.
    const test::PixelStats bar =
        test::stats(frames[k], f.width, f.height, 0.55, 0.95, bar_left, bar_right);
    const test::PixelStats above =
        test::stats(frames[k], f.width, f.height, 0.05, 0.45, bar_left, bar_right);
    EXPECT_GT(bar.mean, 200) << "frame " << k;
    EXPECT_LT(above.mean, 50) << "frame " << k;
  }
}

TEST(FfmpegWriter, AMissingFfmpegIsAnErrorThatSaysWhatToInstall) {
  const fs::path mp4 = scratch("none.mp4");
  try {
    FfmpegWriter video(mp4.string(), VideoFormat{}, "no-such-ffmpeg-here");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-ffmpeg-here was not found"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("Debian: ffmpeg"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(mp4));
}

TEST(FfmpegWriter, AFailingFfmpegLeavesNoFile) {
  const fs::path mp4 = scratch("failed.mp4");
  FfmpegWriter video(mp4.string(), VideoFormat{}, "false");  // exits 1 at once
  try {
    for (int k = 0; k < 50; ++k) video.write(frame_with_bar(640, 480, 0).data());
    video.finish();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_TRUE(m.find("ffmpeg stopped reading frames") != std::string::npos ||
                m.find("ffmpeg failed (exit 1)") != std::string::npos)
        << m;
  }
  EXPECT_FALSE(fs::exists(mp4));
  EXPECT_FALSE(fs::exists(mp4.string() + ".part"));
}

TEST(FfmpegWriter, RefusesAFormatH264CannotTake) {
  VideoFormat odd;
  odd.width = 641;
  EXPECT_THROW(FfmpegWriter(scratch("odd.mp4").string(), odd), std::runtime_error);
  VideoFormat slow;
  slow.fps = 0;
  EXPECT_THROW(FfmpegWriter(scratch("slow.mp4").string(), slow), std::runtime_error);
  EXPECT_THROW(FfmpegWriter("no/such/folder/x.mp4", VideoFormat{}), std::runtime_error);
}

// A folder this process cannot write in: mode 0555, and (for root, whom modes do not stop)
// immutable too where the file system allows it. Undone when it goes.
class UnwritableFolder {
 public:
  explicit UnwritableFolder(const fs::path& dir) : dir_(dir) {
    fs::create_directories(dir_);
    fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
    if (writable()) set_immutable(true);
  }
  ~UnwritableFolder() {
    set_immutable(false);
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
  }
  bool writable() const {  // a file can be made in it
    const fs::path probe = dir_ / "probe";
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT, 0644);
    if (fd < 0) return false;
    ::close(fd);
    fs::remove(probe);
    return true;
  }

 private:
  void set_immutable(bool on) {
    const int fd = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd < 0) return;
    int flags = 0;
    if (::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0) {
      flags = on ? (flags | FS_IMMUTABLE_FL) : (flags & ~FS_IMMUTABLE_FL);
      (void)::ioctl(fd, FS_IOC_SETFLAGS, &flags);
    }
    ::close(fd);
  }
  fs::path dir_;
};

// A folder that cannot be written is said to be one, before ffmpeg starts (it was reported as
// "cannot start ffmpeg: Operation not permitted").
TEST(FfmpegWriter, AFolderThatCannotBeWrittenIsNamed) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ffmpeg_writer" / "read_only";
  const UnwritableFolder folder(dir);
  if (folder.writable()) GTEST_SKIP() << "this process can write in any folder here";
  try {
    FfmpegWriter video((dir / "x.mp4").string(), VideoFormat{});
    FAIL() << "a video was started in a folder that cannot be written";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_TRUE(m.starts_with("cannot write " + (dir / "x.mp4").string() + ": the folder " +
                              dir.string() + " cannot be written ("))
        << m;
  }
}

}  // namespace
}  // namespace smp::render
