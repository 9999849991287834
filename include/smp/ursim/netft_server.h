#pragma once
// An emulated ATI Net F/T at the arm's flange, served over UDP with ATI's RDT protocol (ATI
// 9620-05-NET FT, "UDP Interface Using RDT"; written here from the manual, apart from the
// driver's own reader in ur/netft_protocol.h): a request of 8 bytes (uint16 0x1234, uint16
// command, uint32 sample count, network byte order) starts (0x0002) or stops (0x0000) the
// stream to its sender or sets the software bias (0x0042); a record of 36 bytes (uint32
// rdt_sequence, ft_sequence, status; int32 Fx..Tz in counts) goes out every controller cycle
// while streaming (500 Hz: a real Net F/T streams up to 7 kHz), for sample_count records (0:
// until stopped). The reading is the controller's ft_raw_wrench (the flange's frame and origin),
// the injected sensor faults included: the emulated sensor is the e-series' own, mounted alike.
// Other datagrams are logged and ignored, as the sensor ignores them.
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "smp/ursim/controller.h"
#include "smp/ursim/log.h"

namespace smp::ursim {

struct NetFtServerConfig {
  std::string host = "127.0.0.1";  // an IPv4 address to listen on
  std::uint16_t port = 49152;      // 0: any free port (see port())
  double counts_per_force = 1e6;   // counts per N
  double counts_per_torque = 1e6;  // counts per N m
};

class NetFtServer {
 public:
  // @throw std::runtime_error naming the address when it cannot be bound.
  NetFtServer(Controller& controller, NetFtServerConfig config, Log log = {});
  ~NetFtServer();  // stops and joins
  NetFtServer(const NetFtServer&) = delete;
  NetFtServer& operator=(const NetFtServer&) = delete;

  std::uint16_t port() const noexcept { return port_; }
  std::uint64_t records_sent() const noexcept { return sent_.load(); }

 private:
  void run() noexcept;

  Controller& controller_;
  NetFtServerConfig config_;
  Log log_;
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<std::uint64_t> sent_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace smp::ursim
