#include "smp/ursim/external_control.h"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <thread>

#include "smp/control/fifo_thread.h"

namespace smp::ursim {
namespace {

constexpr int kReverseInts = 8;         // REVERSE_INTERFACE_DATA_DIMENSION
constexpr int kScriptCommandInts = 28;  // SCRIPT_COMMAND_DATA_DIMENSION
constexpr int kConnectAttempts = 5;     // connect_socket_with_retry's max_attempts
constexpr auto kConnectPause = std::chrono::milliseconds(200);  // ... and its dt
constexpr const char* kSocketNames[3] = {"trajectory_socket", "script_command_socket",
                                         "reverse_socket"};

int connect_to(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0) return -1;
  int fd = -1;
  for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (fd < 0) continue;
    if (::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  if (fd >= 0) {
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  return fd;
}

std::int32_t big_endian_int(const unsigned char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return static_cast<std::int32_t>(ntohl(v));
}

// Reads exactly n bytes within timeout_ms (< 0: no limit, but wakes for `stop`); 1 read, 0 timed
// out, -1 closed or failed.
int read_exactly(int fd, unsigned char* out, std::size_t n, int timeout_ms,
                 const std::atomic<bool>& stop) {
  std::size_t got = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (got < n) {
    if (stop.load()) return -1;
    int wait = 100;  // ms, at most: then stop is looked at again
    if (timeout_ms >= 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) return 0;
      wait = static_cast<int>(std::min<long>(left, wait));
    }
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, wait);
    if (r < 0 && errno != EINTR) return -1;
    if (r <= 0) continue;
    const ssize_t k = ::recv(fd, out + got, n - got, 0);
    if (k <= 0) return -1;
    got += static_cast<std::size_t>(k);
  }
  return 1;
}

}  // namespace

std::optional<ExternalControlScript> read_external_control(const std::string& text,
                                                           std::string* why) {
  const auto fail = [&](std::string reason) -> std::optional<ExternalControlScript> {
    if (why != nullptr) *why = std::move(reason);
    return std::nullopt;
  };
  if (text.find("{{") != std::string::npos)
    return fail("the script still has placeholders ({{...}}) the driver should have filled in");
  ExternalControlScript s;
  const std::regex connect(
      R"re(connect_socket_with_retry\(\s*"([^"]*)"\s*,\s*([0-9]+)\s*,\s*"(trajectory_socket|script_command_socket|reverse_socket)"\s*\))re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), connect);
       it != std::sregex_iterator(); ++it) {
    const std::string host = (*it)[1], name = (*it)[3];
    const std::string digits = (*it)[2];
    const int port = digits.size() <= 5 ? std::atoi(digits.c_str()) : 0;
    if (port < 1 || port > 65535)
      return fail(fmt::format("the script connects {} to port {}: not a TCP port", name, digits));
    if (!s.host.empty() && host != s.host)
      return fail(fmt::format("the script connects to two hosts, {} and {}", s.host, host));
    s.host = host;
    (name == "trajectory_socket"       ? s.trajectory_port
     : name == "script_command_socket" ? s.script_command_port
                                       : s.reverse_port) = port;
  }
  if (s.reverse_port == 0 || s.trajectory_port == 0 || s.script_command_port == 0)
    return fail(
        "not UR's external_control.urscript: it does not open the reverse, trajectory and "
        "script command sockets");
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(R"(MULT_jointstate\s*=\s*([0-9.eE+-]+))")))
    return fail("the script has no MULT_jointstate");
  // A number as the whole of `digits`, or NaN (never throws).
  const auto number = [](const std::string& digits) {
    char* end = nullptr;
    const double v = std::strtod(digits.c_str(), &end);
    return end == digits.c_str() + digits.size() ? v : std::nan("");
  };
  s.mult_jointstate = number(m[1]);
  if (!(s.mult_jointstate > 0)) return fail("MULT_jointstate is not positive");
  if (!std::regex_search(
          text, m,
          std::regex(R"(servoj\([^)]*lookahead_time\s*=\s*([0-9.eE+-]+)\s*,\s*gain\s*=\s*([0-9.eE+-]+))")))
    return fail("the script's servoj() has no lookahead_time and gain");
  s.servoj_lookahead_time = number(m[1]);
  if (!(s.servoj_lookahead_time > 0)) return fail("servoj()'s lookahead_time is not positive");
  return s;
}

const char* control_mode_name(ControlMode mode) noexcept {
  switch (mode) {
    case ControlMode::kStopped: return "STOPPED";
    case ControlMode::kUninitialized: return "UNINITIALIZED";
    case ControlMode::kIdle: return "IDLE";
    case ControlMode::kServoJ: return "SERVOJ";
    case ControlMode::kSpeedJ: return "SPEEDJ";
    case ControlMode::kForward: return "FORWARD";
    case ControlMode::kSpeedL: return "SPEEDL";
    case ControlMode::kPose: return "POSE";
    case ControlMode::kFreedrive: return "FREEDRIVE";
    case ControlMode::kToolInContact: return "TOOL_IN_CONTACT";
    case ControlMode::kTorque: return "TORQUE";
  }
  return "UNKNOWN";
}

const char* script_end_text(ScriptEnd end) noexcept {
  switch (end) {
    case ScriptEnd::kRunning: return "running";
    case ScriptEnd::kConnectFailed: return "could not connect back to the driver";
    case ScriptEnd::kReadTimeout: return "socket timed out waiting for command on reverse_socket";
    case ScriptEnd::kStopped: return "control mode STOPPED received";
    case ScriptEnd::kSocketClosed: return "the driver closed the reverse socket";
    case ScriptEnd::kHalted: return "stopped by the controller";
  }
  return "unknown";
}

ExternalControl::ExternalControl(ExternalControlScript script, Log log, int fifo_priority)
    : script_(std::move(script)), log_(std::move(log)) {
  thread_ = std::thread([this] { run(); });
  run_at_fifo(thread_, fifo_priority);  // refused: Controller::fifo_refused() says so
}

ExternalControl::~ExternalControl() {
  stop();
  if (thread_.joinable()) thread_.join();
}

ScriptCommand ExternalControl::command() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return command_;
}

void ExternalControl::stop() noexcept {
  stop_.store(true);
  for (auto& s : sockets_) {
    const int fd = s.load();
    if (fd >= 0) ::shutdown(fd, SHUT_RDWR);  // wakes a blocked read; closed by the thread
  }
}

void ExternalControl::run() noexcept {
  const auto say = [&](const std::string& text) {
    if (log_) log_(text);
  };
  const int ports[3] = {script_.trajectory_port, script_.script_command_port, script_.reverse_port};
  for (int i = 0; i < 3; ++i) {
    int fd = -1;
    for (int attempt = 0; attempt < kConnectAttempts && fd < 0 && !stop_.load(); ++attempt) {
      fd = connect_to(script_.host, ports[i]);
      if (fd < 0) std::this_thread::sleep_for(kConnectPause);
    }
    if (fd < 0) {
      // The real script shows a blocking popup here and waits for an operator's "Continue":
      // with no operator, the program ends.
      say(fmt::format("Error connecting to remote: {} ({}:{}) not connected", kSocketNames[i],
                      script_.host, ports[i]));
      end_.store(ScriptEnd::kConnectFailed);
      for (auto& s : sockets_)
        if (const int open = s.exchange(-1); open >= 0) ::close(open);
      return;
    }
    sockets_[i].store(fd);
    say(fmt::format("Successfully connected to {}", kSocketNames[i]));
  }
  say("ExternalControl: External control active");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    command_.running = true;
  }
  loop(sockets_[2].load());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    command_.running = false;
    command_.mode = ControlMode::kStopped;
    command_.target = {};
  }
  say(fmt::format("ExternalControl: {}; stopj(4.0)", script_end_text(end_.load())));
  for (auto& s : sockets_)
    if (const int fd = s.exchange(-1); fd >= 0) ::close(fd);
}

bool ExternalControl::loop(int reverse) noexcept {
  unsigned char message[4 * kReverseInts];
  unsigned char command[4 * kScriptCommandInts];
  int read_timeout_ms = -1;  // the first read blocks
  while (true) {
    // The script command socket, drained between reverse messages (its own thread in the script).
    if (const int fd = sockets_[1].load(); fd >= 0) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 0) > 0 && read_exactly(fd, command, sizeof command, 50, stop_) == 1) {
        if (log_)
          log_(fmt::format("script command {} (not emulated: ignored)",
                           big_endian_int(command + 4)));
      }
    }
    while (unread_.load() && !stop_.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const int r = read_exactly(reverse, message, sizeof message, read_timeout_ms, stop_);
    if (r == 0) {
      end_.store(ScriptEnd::kReadTimeout);
      return false;
    }
    if (r < 0) {
      end_.store(stop_.load() ? ScriptEnd::kHalted : ScriptEnd::kSocketClosed);
      return false;
    }
    std::int32_t v[kReverseInts];
    for (int i = 0; i < kReverseInts; ++i) v[i] = big_endian_int(message + 4 * i);
    read_timeout_ms = v[0];  // 0 or negative: the next read blocks (robot_receive_timeout.h)
    if (read_timeout_ms <= 0) read_timeout_ms = -1;
    const auto mode = static_cast<ControlMode>(v[7]);
    if (mode == ControlMode::kStopped) {
      end_.store(ScriptEnd::kStopped);
      return false;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    command_.mode = mode;
    for (int i = 0; i < 6; ++i)
      command_.target[static_cast<std::size_t>(i)] =
          static_cast<double>(v[i + 1]) / script_.mult_jointstate;
    ++command_.messages;
  }
}

}  // namespace smp::ursim
