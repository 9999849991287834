#pragma once
// `smp render TRACE [--out FILE] [--camera overview|closeup] [--size WxH] [--fps N] [--quiet]`:
// the run's video (MP4) from its trace, without running physics: the cell posed from the
// recorded poses and drawn by MuJoCo's renderer headless, the time, the state and the sensed
// force overlaid (render/trace_video.h). Default FILE: run.mp4 beside the trace. Exit 0; 2 for a
// bad input (unreadable trace, one without the pose columns, a world that no longer loads);
// 1 when there is no headless OpenGL or ffmpeg fails.
#include <CLI/CLI.hpp>
#include <string>

#include "smp/render/trace_video.h"

namespace smp::cli {

struct VideoArgs {
  std::string camera = "overview";  // overview | closeup
  std::string size = "640x480";     // px, W x H
  int fps = 30;
};

struct RenderArgs {
  std::string trace;
  std::string out;  // empty: run.mp4 beside the trace
  VideoArgs video;
  bool quiet = false;
};

// The --camera, --size and --fps options of `smp render` and `smp run --video`.
void add_video_options(CLI::App& command, VideoArgs& args);
// The options as the renderer takes them; nothing (after printing the error) for a bad size.
std::optional<render::VideoOptions> video_options(const char* command, const VideoArgs& args);

// Writes the video of a trace read back, printing progress unless quiet and a last line:
// "run.mp4: 601 frames, 20.0 s at 30 fps, rendered in 23.4 s (0.86 s per s of run)".
// The exit code as above.
int render_video(const char* command, const Trace& trace, const std::string& path,
                 const render::VideoOptions& options, bool quiet);

CLI::App* add_render(CLI::App& app, RenderArgs& args);
int render(const RenderArgs& args);

}  // namespace smp::cli
