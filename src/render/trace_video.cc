#include "smp/render/trace_video.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "smp/trace/trace_header.h"

namespace smp::render {
namespace {

constexpr const char* kPoseColumns[] = {
    "t",        "x",       "y",       "z",       "robot.qw",    "robot.qx",    "robot.qy",
    "robot.qz", "truth.x", "truth.y", "truth.z", "truth.qw",    "truth.qx",    "truth.qy",
    "truth.qz", "fx",      "fy",      "fz",      "truth.depth", "truth.seated"};

// The columns read once, by name.
struct Columns {
  explicit Columns(const Trace& trace) {
    for (std::size_t i = 0; i < std::size(kPoseColumns); ++i) c[i] = &trace.column(kPoseColumns[i]);
  }
  double at(int column, std::size_t row) const { return (*c[column])[row]; }
  const std::vector<double>* c[std::size(kPoseColumns)];
};

}  // namespace

std::int64_t frame_count(double trace_duration_s, int fps) noexcept {
  if (!(trace_duration_s >= 0.0) || fps < 1) return 0;
  return static_cast<std::int64_t>(std::floor(trace_duration_s * fps + 1e-9)) + 1;
}

void check_video_times(const Trace& trace, int fps) {
  const std::vector<double>& t = trace.column("t");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::isfinite(t[i]) && t[i] >= 0.0 && (i == 0 || t[i] >= t[i - 1])) continue;
    throw std::runtime_error(fmt::format(
        "{}:{}: t = {} s is not a time a video can show (finite, 0 or more, not before the row "
        "above{})",
        trace.path, trace.row_lines[i], t[i], i == 0 ? "" : fmt::format(": {} s", t[i - 1])));
  }
  if (t.empty() || fps < 1) return;
  const double frames = std::floor(t.back() * fps + 1e-9) + 1.0;  // frame_count, in doubles
  if (frames > static_cast<double>(kMaxVideoFrames))
    throw std::runtime_error(fmt::format(
        "{}: a video of its {:g} s at {} fps would have {:.0f} frames, more than the {} a video "
        "may have (an hour at 30 fps): render a trace of a shorter run",
        trace.path, t.back(), fps, frames, kMaxVideoFrames));
}

void check_video_columns(const Trace& trace) {
  std::string missing;
  for (const char* c : kPoseColumns)
    if (!trace.has(c)) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", c);
  if (missing.empty()) return;
  const bool replay = !header_values(trace.header, "replay-of").empty();
  throw std::runtime_error(fmt::format(
      "{}: a video needs the poses the trace lacks: no column {}{}", trace.path, missing,
      replay ? " (a replay's trace has no ground truth: render the trace it replayed)"
             : " (a trace of `smp run` in the simulated cell has them, unless it was recorded "
               "before the trace had truth.qw ... truth.qz: run it again)"));
}

VideoReport render_trace_video(const Trace& trace, const sim::WorldConfig& world,
                               const std::string& path, const VideoOptions& options,
                               const std::string& caption, const VideoProgress& progress) {
  check_video_columns(trace);
  if (trace.rows() == 0) throw std::runtime_error(trace.path + ": the trace has no rows");
  check_video_times(trace, options.format.fps);
  const auto start = std::chrono::steady_clock::now();
  const Columns col(trace);
  const std::size_t rows = trace.rows();
  VideoReport report;
  report.path = path;
  report.trace_duration_s = col.at(0, rows - 1);
  const int fps = options.format.fps;
  const std::int64_t frames = frame_count(report.trace_duration_s, fps);

  CellScene scene(world);
  CellRenderer renderer(scene, options.format, options.camera, report.trace_duration_s);
  report.gl = renderer.gl();
  FfmpegWriter video(path, options.format, options.ffmpeg);
  std::size_t row = 0;
  for (std::int64_t k = 0; k < frames; ++k) {
    if (options.stop != nullptr && *options.stop != 0)  // (the writer's destructor cleans up)
      throw std::runtime_error(
          fmt::format("interrupted at frame {} of {}: no video written", k, frames));
    const double t = static_cast<double>(k) / fps;  // s
    while (row + 1 < rows && col.at(0, row + 1) <= t + 1e-9) ++row;
    const Pose tool(Vec3(col.at(1, row), col.at(2, row), col.at(3, row)),
                    Quat(col.at(4, row), col.at(5, row), col.at(6, row), col.at(7, row)));
    const Pose part(Vec3(col.at(8, row), col.at(9, row), col.at(10, row)),
                    Quat(col.at(11, row), col.at(12, row), col.at(13, row), col.at(14, row)));
    if (!tool.position.allFinite() || !part.position.allFinite() ||
        !tool.orientation.coeffs().allFinite() || !part.orientation.coeffs().allFinite()) {
      throw std::runtime_error(fmt::format("{}:{}: a pose in the trace is not finite", trace.path,
                                           trace.row_lines[row]));
    }
    scene.set_pose(tool, part);
    FrameText text;
    text.t = col.at(0, row);
    text.state = trace.states[row];
    text.force = Vec3(col.at(15, row), col.at(16, row), col.at(17, row));
    text.depth = col.at(18, row);
    text.seated = col.at(19, row) > 0.5;
    text.caption = caption;
    video.write(renderer.draw(text).data());
    if (progress) progress(k + 1, frames);
  }
  video.finish();
  report.frames = video.frames();
  report.duration_s = static_cast<double>(report.frames) / fps;
  report.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace smp::render
