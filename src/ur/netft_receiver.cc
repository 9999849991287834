#include "smp/ur/netft_receiver.h"

#include <fmt/format.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

#include "smp/ur/netft_protocol.h"

namespace smp::ur {
namespace {

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A UDP socket connected to host:port, or -1 and *why.
int connect_udp(const std::string& host, int port, std::string& why) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (const int e = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
      e != 0) {
    why = gai_strerror(e);
    return -1;
  }
  int fd = -1;
  for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (fd >= 0 && ::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      why = std::strerror(errno);
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  return fd;
}

}  // namespace

NetFtReceiver::NetFtReceiver(const UrNetFt& config) : config_(config) {
  const std::string where = fmt::format("the Net F/T at {}:{}", config.host, config.port);
  std::string why;
  fd_ = connect_udp(config.host, config.port, why);
  if (fd_ < 0) throw NetFtError(fmt::format("{}: {}", where, why));
  const auto start = netft::request(netft::kStartStreaming, 0);
  if (::send(fd_, start.data(), start.size(), 0) != static_cast<ssize_t>(start.size())) {
    const std::string e = std::strerror(errno);
    ::close(fd_);
    throw NetFtError(fmt::format("{}: the start request was not sent: {}", where, e));
  }
  // The first record, here: a sensor that does not answer is an error before anything moves.
  const std::int64_t deadline = steady_ns() + static_cast<std::int64_t>(config.connect_timeout * 1e9);
  std::uint8_t buffer[64];
  bool first = false;
  while (!first && steady_ns() < deadline) {
    pollfd p{fd_, POLLIN, 0};
    const auto left_ms = static_cast<int>((deadline - steady_ns()) / 1'000'000);
    if (::poll(&p, 1, std::max(left_ms, 1)) <= 0) continue;
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n < 0) {
      why = std::strerror(errno);  // e.g. ECONNREFUSED: nothing listens there
      break;
    }
    first = take(buffer, static_cast<std::size_t>(n));
  }
  if (!first) {
    ::close(fd_);
    throw NetFtError(fmt::format(
        "{}: no RDT record within {} s{}{} (is it powered, on this address, and RDT enabled?)",
        where, config.connect_timeout, why.empty() ? "" : ": ", why));
  }
  thread_ = std::thread([this] { receive(); });
}

NetFtReceiver::~NetFtReceiver() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  const auto stop = netft::request(netft::kStopStreaming, 0);
  ::send(fd_, stop.data(), stop.size(), 0);
  ::close(fd_);
}

NetFtCounts NetFtReceiver::counts() const noexcept {
  return {records_.load(), lost_.load(), repeated_.load(), malformed_.load(), errored_.load()};
}

bool NetFtReceiver::take(const std::uint8_t* data, std::size_t size) noexcept {
  const auto record = netft::read_record(std::span(data, size));
  if (!record) {
    malformed_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (record->status != 0) {
    errored_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (have_sequence_) {
    const std::uint32_t step = record->rdt_sequence - sample_.rdt_sequence;  // mod 2^32
    if (step == 0 || step > 0x80000000u) {  // the same record again, or an older one
      repeated_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    lost_.fetch_add(step - 1, std::memory_order_relaxed);
  }
  have_sequence_ = true;
  const auto& c = record->counts;
  for (std::size_t i = 0; i < 3; ++i) {
    sample_.wrench.vector[static_cast<int>(i)] = c[i] / config_.counts_per_force;
    sample_.wrench.vector[static_cast<int>(i) + 3] = c[i + 3] / config_.counts_per_torque;
  }
  sample_.rdt_sequence = record->rdt_sequence;
  sample_.records = records_.fetch_add(1, std::memory_order_relaxed) + 1;
  latest_.publish(sample_);
  return true;
}

void NetFtReceiver::receive() noexcept {
  std::uint8_t buffer[64];
  while (!stop_.load(std::memory_order_relaxed)) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;  // ms: then stop_ is looked at again
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n >= 0) take(buffer, static_cast<std::size_t>(n));
  }
}

}  // namespace smp::ur
