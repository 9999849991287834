#include "smp/ursim/netft_server.h"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace smp::ursim {
namespace {

constexpr std::uint16_t kHeader = 0x1234;  // every request's first field
constexpr std::uint16_t kStop = 0x0000, kStart = 0x0002, kBias = 0x0042;
constexpr std::size_t kRequestBytes = 8, kRecordBytes = 36;

void put32(std::uint8_t* p, std::uint32_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v >> 24);
  p[1] = static_cast<std::uint8_t>(v >> 16);
  p[2] = static_cast<std::uint8_t>(v >> 8);
  p[3] = static_cast<std::uint8_t>(v);
}

std::uint32_t get32(const std::uint8_t* p) noexcept {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}

// A value in counts, as the sensor's int32 holds it (saturating).
std::int32_t counts(double value, double per_unit) noexcept {
  const double c = std::round(value * per_unit);
  constexpr double lo = std::numeric_limits<std::int32_t>::min();
  constexpr double hi = std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(std::clamp(c, lo, hi));
}

}  // namespace

NetFtServer::NetFtServer(Controller& controller, NetFtServerConfig config, Log log)
    : controller_(controller), config_(std::move(config)), log_(std::move(log)) {
  const std::string where = fmt::format("the Net F/T on {}:{}", config_.host, config_.port);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(config_.port);
  if (::inet_pton(AF_INET, config_.host.c_str(), &a.sin_addr) != 1)
    throw std::runtime_error(fmt::format("{}: not an IPv4 address", where));
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    const std::string e = std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    throw std::runtime_error(fmt::format("{}: {}", where, e));
  }
  socklen_t n = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n);
  port_ = ntohs(a.sin_port);
  thread_ = std::thread([this] { run(); });
}

NetFtServer::~NetFtServer() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  ::close(fd_);
}

void NetFtServer::run() noexcept {
  const auto say = [&](const std::string& line) {
    if (log_) log_(line);
  };
  sockaddr_in peer{};
  bool streaming = false;
  std::uint32_t left = 0;  // records still to send (0: until stopped)
  std::uint32_t rdt_sequence = 0;
  double bias[6] = {};  // N, N m: the software bias, taken off every record
  ControllerState state;
  std::uint64_t cycle = controller_.latest(state);
  std::uint8_t in[64], out[kRecordBytes];
  while (!stop_.load()) {
    // The requests that came since the last cycle.
    for (;;) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n =
          ::recvfrom(fd_, in, sizeof in, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &len);
      if (n < 0) break;
      const std::uint16_t header = static_cast<std::uint16_t>(in[0] << 8 | in[1]);
      const std::uint16_t command = static_cast<std::uint16_t>(in[2] << 8 | in[3]);
      if (static_cast<std::size_t>(n) != kRequestBytes || header != kHeader) {
        say(fmt::format("Net F/T: ignored a datagram of {} bytes (an RDT request has {}, header "
                        "0x1234)",
                        n, kRequestBytes));
        continue;
      }
      if (command == kStart) {
        peer = from;
        streaming = true;
        left = get32(in + 4);
        say(fmt::format("Net F/T: streaming to port {} ({} records)", ntohs(from.sin_port),
                        left == 0 ? std::string("until stopped") : std::to_string(left)));
      } else if (command == kStop) {
        streaming = false;
        say("Net F/T: stopped");
      } else if (command == kBias) {
        for (std::size_t i = 0; i < 6; ++i) bias[i] = state.ft_raw_wrench[i];
        say("Net F/T: software bias set");
      } else {
        say(fmt::format("Net F/T: ignored command 0x{:04x}", command));
      }
    }
    const std::uint64_t next = controller_.wait_cycle(cycle, 0.01, state);
    if (next == cycle || !streaming) {
      cycle = next;
      continue;
    }
    cycle = next;
    put32(out, ++rdt_sequence);
    put32(out + 4, static_cast<std::uint32_t>(cycle));  // one sample per controller cycle
    put32(out + 8, 0);                                  // status: healthy
    for (std::size_t i = 0; i < 6; ++i) {
      const double per = i < 3 ? config_.counts_per_force : config_.counts_per_torque;
      put32(out + 12 + 4 * i,
            static_cast<std::uint32_t>(counts(state.ft_raw_wrench[i] - bias[i], per)));
    }
    ::sendto(fd_, out, sizeof out, 0, reinterpret_cast<const sockaddr*>(&peer), sizeof peer);
    sent_.fetch_add(1);
    if (left > 0 && --left == 0) streaming = false;
  }
}

}  // namespace smp::ursim
