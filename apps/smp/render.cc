#include "render.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string_view>

#include "cli_support.h"
#include "smp/trace/trace_header.h"

namespace smp::cli {

namespace fs = std::filesystem;

void add_video_options(CLI::App& command, VideoArgs& a) {
  command.add_option("--camera", a.camera, "video camera: overview or closeup (the mating faces)")
      ->check(CLI::IsMember({"overview", "closeup"}));
  command.add_option("--size", a.size, "video frame size in px, WxH (even sides)");
  command.add_option("--fps", a.fps, "video frames per second")->check(whole_number(1, 240));
}

std::optional<render::VideoOptions> video_options(const char* command, const VideoArgs& a) {
  render::VideoOptions o;
  // WxH, each side plain digits read whole (sscanf's %d wrapped 4294967936 to 640).
  const auto side = [](std::string_view text) -> long long {
    long long n = -1;
    const auto [at, error] = std::from_chars(text.data(), text.data() + text.size(), n);
    return (!text.empty() && std::isdigit(static_cast<unsigned char>(text[0])) &&
            error == std::errc() && at == text.data() + text.size())
               ? n
               : -1;
  };
  const std::string_view size(a.size);
  const std::size_t x = size.find('x');
  const long long w = x == std::string_view::npos ? -1 : side(size.substr(0, x));
  const long long h = x == std::string_view::npos ? -1 : side(size.substr(x + 1));
  if (w < 16 || h < 16 || w > 4096 || h > 4096 || w % 2 != 0 || h % 2 != 0) {
    print_error(command, fmt::format("--size: '{}' is not WxH in px with even sides from 16 to "
                                     "4096 (640x480, 1280x720)",
                                     a.size));
    return std::nullopt;
  }
  o.format.width = static_cast<int>(w);
  o.format.height = static_cast<int>(h);
  o.format.fps = a.fps;
  o.camera = a.camera == "closeup" ? render::CameraView::kCloseup : render::CameraView::kOverview;
  return o;
}

int render_video(const char* command, const Trace& trace, const std::string& path,
                 const render::VideoOptions& options, bool quiet) {
  try {
    render::check_video_columns(trace);
    render::check_video_times(trace, options.format.fps);
  } catch (const std::exception& e) {
    print_error(command, e.what());
    return kExitBadInput;
  }
  sim::WorldLoad world = sim::world_of_trace(trace);
  if (print_diagnostics(world.diagnostics)) return kExitBadInput;
  const std::vector<std::string> skills = header_values(trace.header, "skill");
  const std::string caption = fmt::format(
      "{}{}", skills.empty() ? "" : fs::path(skills.front()).filename().string() + " in ",
      world.name);
  const bool tty = isatty(STDERR_FILENO) != 0;
  std::int64_t shown = -1;
  const auto progress = [&](std::int64_t frame, std::int64_t frames) {
    if (quiet) return;
    const std::int64_t percent = 100 * frame / frames;
    if (tty) {
      if (percent != shown)
        fmt::print(stderr, "\rvideo: frame {}/{} ({}%)", frame, frames, percent);
      if (frame == frames) fmt::print(stderr, "\n");
    } else if (percent / 25 != shown / 25 || frame == frames) {
      fmt::print(stderr, "video: frame {}/{} ({}%)\n", frame, frames, percent);
    }
    shown = percent;
  };
  render::VideoReport r;
  try {
    // Ctrl-C or SIGTERM: the frame being drawn is the last, ffmpeg is stopped and its partial
    // file and log are removed (a SIGKILL leaves them: nothing can run then).
    const StopSignals signals;
    render::VideoOptions stoppable = options;
    stoppable.stop = StopSignals::flag();
    r = render::render_trace_video(trace, *world.world, path, stoppable, caption, progress);
  } catch (const std::exception& e) {
    if (tty && shown >= 0 && !quiet) fmt::print(stderr, "\n");
    print_error(command, fmt::format("no video: {}", e.what()));
    return kExitFailure;
  }
  fmt::print("{}: {} frames, {:.1f} s at {} fps, rendered in {:.1f} s ({:.2f} s per s of run)\n",
             r.path, r.frames, r.duration_s, options.format.fps, r.wall_time_s,
             r.wall_time_s / std::max(r.trace_duration_s, 1e-9));
  return kExitSuccess;
}

CLI::App* add_render(CLI::App& app, RenderArgs& a) {
  CLI::App* c = app.add_subcommand(
      "render", "a run's video (MP4) from its trace, without running physics (MuJoCo, ffmpeg)");
  c->add_option("trace", a.trace, "trace.csv of `smp run`")->required();
  c->add_option("--out", a.out, "the video (default: run.mp4 beside the trace)");
  add_video_options(*c, a.video);
  c->add_flag("--quiet", a.quiet, "no progress");
  return c;
}

int render(const RenderArgs& a) {
  const std::optional<render::VideoOptions> options = video_options("render", a.video);
  if (!options) return kExitBadInput;
  Trace trace;
  try {
    trace = read_trace_thinned(a.trace, kMaxFigureRows);
    warn_if_last_row_cut("render", trace);
  } catch (const std::exception& e) {
    print_error("render", e.what());
    return kExitBadInput;
  }
  const std::string out =
      a.out.empty() ? (fs::path(a.trace).parent_path() / "run.mp4").string() : a.out;
  return render_video("render", trace, out, *options, a.quiet);
}

}  // namespace smp::cli
