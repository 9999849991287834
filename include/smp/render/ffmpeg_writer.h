#pragma once
// Frames to an MP4 file (H.264, yuv420p: what every player plays) through ffmpeg, run as a child
// process reading raw RGB frames on a pipe. The file appears whole or not at all: ffmpeg writes
// PATH.part, renamed to PATH when it has finished well.
#include <sys/types.h>

#include <cstdint>
#include <string>

namespace smp::render {

struct VideoFormat {
  int width = 640;        // px, even (H.264 in yuv420p)
  int height = 480;       // px, even
  int fps = 30;           // frames per second
  bool bottom_up = true;  // rows come bottom first (OpenGL's order): ffmpeg flips them
};

class FfmpegWriter {
 public:
  // Starts `ffmpeg` (a program name looked up on PATH, or a path). @throw std::runtime_error
  // when it cannot be started ("ffmpeg was not found: ... (Debian: ffmpeg)") or the format is bad.
  FfmpegWriter(const std::string& path, const VideoFormat& format,
               const std::string& ffmpeg = "ffmpeg");
  ~FfmpegWriter();  // an unfinished video is abandoned: ffmpeg stopped, PATH.part removed
  FfmpegWriter(const FfmpegWriter&) = delete;
  FfmpegWriter& operator=(const FfmpegWriter&) = delete;

  // One frame of width x height x 3 bytes. @throw std::runtime_error when ffmpeg has gone
  // (with the end of what it printed).
  void write(const std::uint8_t* rgb);
  // Closes the pipe, waits for ffmpeg and renames PATH.part to PATH. @throw std::runtime_error
  // when ffmpeg failed (with the end of what it printed).
  void finish();
  std::int64_t frames() const noexcept { return frames_; }

 private:
  std::string failure(const std::string& what) const;
  void abandon() noexcept;

  std::string path_, part_path_, log_path_;
  VideoFormat format_;
  pid_t child_ = -1;
  int pipe_ = -1;  // ffmpeg's stdin
  std::int64_t frames_ = 0;
};

}  // namespace smp::render
