#pragma once
// A run's video from its trace (what `smp run --video` and `smp render` write): the cell posed
// at each frame's time from the recorded poses (the tool as read, the part's true pose), drawn
// by MuJoCo's renderer headless, with the time, the state and the sensed force, encoded by
// ffmpeg. No physics runs: the trace holds every pose.
#include <csignal>
#include <cstdint>
#include <functional>
#include <string>

#include "smp/render/cell_renderer.h"
#include "smp/sim/world_file.h"
#include "smp/trace/trace_reader.h"

namespace smp::render {

struct VideoOptions {
  VideoFormat format;  // 640 x 480 at 30 fps
  CameraView camera = CameraView::kOverview;
  std::string ffmpeg = "ffmpeg";  // the program
  // Nonzero (may be null; set by a signal handler): no further frame is drawn, the video is
  // abandoned (ffmpeg stopped, its partial file and log removed) and render_trace_video throws.
  const volatile std::sig_atomic_t* stop = nullptr;
};

struct VideoReport {
  std::string path;
  std::int64_t frames = 0;
  double duration_s = 0.0;        // s, frames / fps
  double trace_duration_s = 0.0;  // s, the trace's last skill time
  double wall_time_s = 0.0;       // s, rendering and encoding
  std::string gl;                 // the OpenGL context's description
};

// Frame k shows the trace's last row at or before t = k / fps, for k = 0 .. floor(T fps) with
// T the trace's last time: floor(T fps) + 1 frames.
std::int64_t frame_count(double trace_duration_s, int fps) noexcept;

// The trace columns a video needs: t, state, x, y, z, robot.qw ... robot.qz, truth.x ...
// truth.z, truth.qw ... truth.qz, fx, fy, fz (docs/trace.md).
// @throw std::runtime_error "TRACE: ... has no column truth.qw, ..." saying what is missing and
// why (a replay's trace has no ground truth; a trace older than the pose columns).
void check_video_columns(const Trace& trace);

// The most frames a video may have: an hour at 30 fps (a real-time run on a robot of an hour
// shown whole; a trace's last time of 1e6 s would otherwise start 3e7 frames).
inline constexpr std::int64_t kMaxVideoFrames = 108'000;

// The trace's times can be shown: each finite, 0 or more and not before the row above, and the
// video of the last at `fps` at most kMaxVideoFrames frames.
// @throw std::runtime_error "TRACE:LINE: t = nan ..." at the first row that is not, or saying
// how many frames the video would have against the cap.
void check_video_times(const Trace& trace, int fps);

using VideoProgress = std::function<void(std::int64_t frame, std::int64_t frames)>;

// Writes the video (whole or not at all). `caption` is drawn on every frame.
// @throw std::runtime_error for a trace without the columns or rows, no headless OpenGL,
// ffmpeg missing or failing (its message), an unwritable path.
VideoReport render_trace_video(const Trace& trace, const sim::WorldConfig& world,
                               const std::string& path, const VideoOptions& options,
                               const std::string& caption = "", const VideoProgress& progress = {});

}  // namespace smp::render
