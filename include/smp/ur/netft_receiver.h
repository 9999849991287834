#pragma once
// The records of an ATI Net F/T (or Axia80) on its RDT stream (ur/netft_protocol.h): a UDP
// socket to the sensor, the request to stream, and a thread of its own that decodes every record
// into newtons and newton metres (the sensor's counts per force and per torque) and publishes
// the newest (ur/latest_value.h). A record is new when its rdt_sequence is one more than the
// last one's; a gap counts the lost records, an old or repeated one is counted and not used, a
// datagram of the wrong size or a record whose status word is not 0 is counted and not used.
// read from any thread; the cycle's call (latest) copies plain numbers.
#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <thread>

#include "smp/spatial/wrench.h"
#include "smp/ur/latest_value.h"
#include "smp/ur/ur_robot_config.h"

namespace smp::ur {

// No sensor at the address, or no record from it within its connect_timeout.
class NetFtError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NetFtSample {
  Wrench wrench;                   // N, N m: the sensor's frame, about its origin
  std::uint32_t rdt_sequence = 0;  // the record's
  std::uint64_t records = 0;       // new records taken so far (this one included)
};

struct NetFtCounts {
  std::uint64_t records = 0, lost = 0, repeated = 0, malformed = 0, errored = 0;
};

class NetFtReceiver {
 public:
  // Sends the start request and waits for the first record. @throw NetFtError naming the
  // sensor's address and what failed.
  explicit NetFtReceiver(const UrNetFt& config);
  ~NetFtReceiver();  // sends the stop request, joins the thread
  NetFtReceiver(const NetFtReceiver&) = delete;
  NetFtReceiver& operator=(const NetFtReceiver&) = delete;

  void latest(NetFtSample& out) noexcept { latest_.read(out); }  // the reader's thread
  NetFtCounts counts() const noexcept;
  const UrNetFt& config() const noexcept { return config_; }

 private:
  void receive() noexcept;
  bool take(const std::uint8_t* data, std::size_t size) noexcept;  // true: a new record

  UrNetFt config_;
  int fd_ = -1;
  LatestValue<NetFtSample> latest_;
  NetFtSample sample_;  // the thread's
  bool have_sequence_ = false;
  std::atomic<std::uint64_t> records_{0}, lost_{0}, repeated_{0}, malformed_{0}, errored_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace smp::ur
