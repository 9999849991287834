#include "smp/render/ffmpeg_writer.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "smp/files/read_file.h"
extern char** environ;

namespace smp::render {
namespace {

// The last `lines` lines of a text file (ffmpeg's messages), joined by "; ".
constexpr std::uintmax_t kMaxLogBytes = 16 << 20;  // ffmpeg at -loglevel error writes a few lines

std::string tail_of(const std::string& path, std::size_t lines) {
  std::string text;
  try {
    text = files::read_regular_file(path, kMaxLogBytes, "ffmpeg's log");
  } catch (const files::ReadError& e) {
    return e.what();
  }
  std::istringstream in(text);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) all.push_back(line);
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i)
    out += (out.empty() ? "" : "; ") + all[i];
  return out;
}

}  // namespace

FfmpegWriter::FfmpegWriter(const std::string& path, const VideoFormat& format,
                           const std::string& ffmpeg)
    : path_(path), part_path_(path + ".part"), log_path_(path + ".ffmpeg.log"), format_(format) {
  if (format.width < 16 || format.height < 16 || format.width % 2 != 0 || format.height % 2 != 0) {
    throw std::runtime_error(
        fmt::format("a video frame must be at least 16x16 px with even sides, not {}x{}",
                    format.width, format.height));
  }
  if (format.fps < 1 || format.fps > 240)
    throw std::runtime_error(fmt::format("frames per second must be 1-240, not {}", format.fps));
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder))
    throw std::runtime_error(fmt::format("cannot write {}: no folder {}", path, folder.string()));
  // ffmpeg's log is opened here, not by the child: a folder that cannot be written is said to
  // be one (an immutable or read-only folder made posix_spawn fail as "cannot start ffmpeg").
  const int log = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0)
    throw std::runtime_error(fmt::format("cannot write {}: the folder {} cannot be written ({})",
                                         path, folder.empty() ? "." : folder.string(),
                                         std::strerror(errno)));
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    const int error = errno;
    close(log);
    std::remove(log_path_.c_str());
    throw std::runtime_error(fmt::format("cannot make a pipe to ffmpeg: {}", std::strerror(error)));
  }
  const std::string size = fmt::format("{}x{}", format.width, format.height);
  const std::string rate = std::to_string(format.fps);
  std::vector<std::string> args = {ffmpeg, "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                   "-f",   "rawvideo", "-pix_fmt",     "rgb24",     "-s",    size,
                                   "-r",   rate,       "-i",           "pipe:0"};
  if (format.bottom_up) args.insert(args.end(), {"-vf", "vflip"});
  args.insert(args.end(), {"-c:v", "libx264", "-preset", "veryfast", "-crf", "23", "-pix_fmt",
                           "yuv420p", "-movflags", "+faststart", "-f", "mp4",
                           // "file:" makes ffmpeg take the path as a file's whatever it looks
                           // like (an --out of "-y" or "http:x.mp4" is no option or URL).
                           "file:" + part_path_});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log, STDERR_FILENO);
  const int rc = posix_spawnp(&child_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  close(log);
  if (rc != 0) {
    close(fds[1]);
    child_ = -1;
    std::remove(log_path_.c_str());
    throw std::runtime_error(
        rc == ENOENT ? fmt::format("{} was not found: videos need ffmpeg (Debian: ffmpeg; "
                                   "scripts/setup.sh installs it)",
                                   ffmpeg)
                     : fmt::format("cannot start {}: {}", ffmpeg, std::strerror(rc)));
  }
  pipe_ = fds[1];
}

FfmpegWriter::~FfmpegWriter() { abandon(); }

std::string FfmpegWriter::failure(const std::string& what) const {
  const std::string said = tail_of(log_path_, 3);
  return said.empty() ? what : fmt::format("{}: {}", what, said);
}

void FfmpegWriter::abandon() noexcept {
  if (pipe_ >= 0) close(pipe_);
  pipe_ = -1;
  if (child_ > 0) {
    kill(child_, SIGTERM);
    int status = 0;
    while (waitpid(child_, &status, 0) < 0 && errno == EINTR) {
    }
    child_ = -1;
    std::remove(part_path_.c_str());
  }
  std::remove(log_path_.c_str());
}

void FfmpegWriter::write(const std::uint8_t* rgb) {
  if (pipe_ < 0) throw std::logic_error("FfmpegWriter::write after finish");
  const std::size_t bytes = static_cast<std::size_t>(format_.width) * format_.height * 3;
  // A write to a pipe whose reader has gone raises SIGPIPE: ignored here, the write fails.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &previous);
  std::size_t done = 0;
  int error = 0;
  while (done < bytes) {
    const ssize_t n = ::write(pipe_, rgb + done, bytes - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = errno;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  sigaction(SIGPIPE, &previous, nullptr);
  if (done < bytes) {
    close(pipe_);
    pipe_ = -1;
    int status = 0;
    waitpid(child_, &status, 0);
    child_ = -1;
    std::remove(part_path_.c_str());
    const std::string message = failure(fmt::format(
        "ffmpeg stopped reading frames at frame {} ({})", frames_ + 1, std::strerror(error)));
    std::remove(log_path_.c_str());
    throw std::runtime_error(message);
  }
  ++frames_;
}

void FfmpegWriter::finish() {
  if (pipe_ < 0) throw std::logic_error("FfmpegWriter::finish twice");
  close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (waitpid(child_, &status, 0) < 0 && errno == EINTR) {
  }
  child_ = -1;
  std::string message;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    message = failure(
        WIFEXITED(status)
            ? fmt::format("ffmpeg failed (exit {}) writing {}", WEXITSTATUS(status), path_)
            : fmt::format("ffmpeg was killed (signal {}) writing {}", WTERMSIG(status), path_));
  } else if (std::rename(part_path_.c_str(), path_.c_str()) != 0) {
    message = fmt::format("cannot rename {} to {}: {}", part_path_, path_, std::strerror(errno));
  }
  std::remove(log_path_.c_str());
  if (!message.empty()) {
    std::remove(part_path_.c_str());
    throw std::runtime_error(message);
  }
}

}  // namespace smp::render
