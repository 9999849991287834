// ATI's RDT protocol on the driver's side: requests and records to the byte of ATI's manual,
// and the receiver against a sensor played by hand on loopback: records scaled by the counts per
// force and per torque, a gap counted as lost records, a repeated or old record, a datagram of
// the wrong size and one with an error status counted and not used; a sensor that does not
// answer is an error naming its address. Then the emulator's Net F/T (ursim/netft_server.h), the
// other implementation of the protocol, streams the controller's flange reading to the receiver.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

#include "smp/ur/netft_protocol.h"
#include "smp/ur/netft_receiver.h"
#include "smp/ursim/controller.h"
#include "smp/ursim/netft_server.h"
#include "ursim/test_sources.h"

namespace smp::ur {
namespace {

using namespace std::chrono_literals;

std::vector<std::uint8_t> record_bytes(std::uint32_t rdt, std::uint32_t status,
                                       const std::array<std::int32_t, 6>& c) {
  std::vector<std::uint8_t> b;
  const auto put = [&](std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<std::uint8_t>(v >> s));
  };
  put(rdt);
  put(rdt * 7);  // ft_sequence
  put(status);
  for (const std::int32_t v : c) put(static_cast<std::uint32_t>(v));
  return b;
}

TEST(NetFtProtocol, RequestsAndRecordsAreAtisBytes) {
  EXPECT_EQ(netft::request(netft::kStartStreaming, 0),
            (std::array<std::uint8_t, 8>{0x12, 0x34, 0x00, 0x02, 0, 0, 0, 0}));
  EXPECT_EQ(netft::request(netft::kStopStreaming, 0x01020304),
            (std::array<std::uint8_t, 8>{0x12, 0x34, 0x00, 0x00, 1, 2, 3, 4}));
  const auto bytes = record_bytes(5, 0, {1, -2, 3, -4, 5, -2147483647});
  const auto r = netft::read_record(bytes);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rdt_sequence, 5u);
  EXPECT_EQ(r->ft_sequence, 35u);
  EXPECT_EQ(r->counts, (std::array<std::int32_t, 6>{1, -2, 3, -4, 5, -2147483647}));
  std::string why;
  EXPECT_FALSE(netft::read_record(std::span(bytes).first(35), &why));
  EXPECT_EQ(why, "a datagram of 35 bytes, where an RDT record has 36");
}

// A sensor played by hand: a UDP socket on loopback that answers the start request's sender.
struct HandSensor {
  HandSensor() {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = 0;
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t n = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
    port = ntohs(a.sin_port);
  }
  ~HandSensor() { ::close(fd); }
  // Waits for the start request, then sends `datagrams` to its sender.
  void answer(const std::vector<std::vector<std::uint8_t>>& datagrams) {
    std::uint8_t in[16];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd, in, sizeof in, 0, reinterpret_cast<sockaddr*>(&from), &len);
    request.assign(in, in + std::max<ssize_t>(n, 0));
    for (const auto& d : datagrams) {
      ::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&from), len);
      std::this_thread::sleep_for(1ms);
    }
  }
  int fd = -1;
  int port = 0;
  std::vector<std::uint8_t> request;
};

TEST(NetFtReceiver, ScalesRecordsAndCountsWhatItDoesNotUse) {
  HandSensor sensor;
  UrNetFt config;
  config.host = "127.0.0.1";
  config.port = sensor.port;
  config.counts_per_force = 1e6;   // counts per N
  config.counts_per_torque = 2e6;  // counts per N m
  std::thread play([&] {
    sensor.answer({record_bytes(1, 0, {1'000'000, -2'500'000, 0, 2'000'000, 0, -500'000}),
                   record_bytes(2, 0, {0, 0, 0, 0, 0, 0}),
                   record_bytes(5, 0, {0, 0, 0, 0, 0, 0}),         // 3 and 4 lost
                   record_bytes(5, 0, {0, 0, 0, 0, 0, 0}),         // repeated
                   record_bytes(4, 0, {0, 0, 0, 0, 0, 0}),         // old
                   {0x00, 0x01, 0x02},                            // malformed
                   record_bytes(6, 0x80000000u, {0, 0, 0, 0, 0, 0}),  // an error status
                   record_bytes(7, 0, {3'000'000, 0, 0, 0, 0, 4'000'000})});
  });
  NetFtReceiver receiver(config);
  play.join();
  EXPECT_EQ(sensor.request, (std::vector<std::uint8_t>{0x12, 0x34, 0x00, 0x02, 0, 0, 0, 0}));
  for (int i = 0; i < 100 && receiver.counts().records < 4; ++i) std::this_thread::sleep_for(5ms);
  const NetFtCounts c = receiver.counts();
  EXPECT_EQ(c.records, 4u);  // 1, 2, 5, 7
  EXPECT_EQ(c.lost, 3u);     // 3, 4 and 6 (6 came with an error status: not used, and lost)
  EXPECT_EQ(c.repeated, 2u);
  EXPECT_EQ(c.malformed, 1u);
  EXPECT_EQ(c.errored, 1u);
  NetFtSample s;
  receiver.latest(s);
  EXPECT_EQ(s.rdt_sequence, 7u);
  EXPECT_EQ(s.records, 4u);
  EXPECT_DOUBLE_EQ(s.wrench.force().x(), 3.0);  // N
  EXPECT_DOUBLE_EQ(s.wrench.torque().z(), 2.0);  // N m
}

TEST(NetFtReceiver, ASensorThatDoesNotAnswerIsNamed) {
  HandSensor silent;  // bound, never answers
  UrNetFt config;
  config.host = "127.0.0.1";
  config.port = silent.port;
  config.connect_timeout = 0.2;
  try {
    NetFtReceiver receiver(config);
    FAIL() << "no error";
  } catch (const NetFtError& e) {
    EXPECT_NE(std::string(e.what()).find("the Net F/T at 127.0.0.1:" + std::to_string(silent.port) +
                                         ": no RDT record within 0.2 s"),
              std::string::npos)
        << e.what();
  }
}

TEST(NetFtReceiver, ReadsTheEmulatedSensorsFlangeReading) {
  smp::ursim::test::StillSource source;
  source.ft_raw_wrench = {1.5, -2.0, 9.81, 0.1, -0.2, 0.05};  // N, N m: the flange's frame
  smp::ursim::ControllerConfig cc;
  cc.powered_on = true;
  smp::ursim::Controller controller(source, cc);
  smp::ursim::NetFtServerConfig sc;
  sc.host = "127.0.0.1";
  sc.port = 0;
  smp::ursim::NetFtServer server(controller, sc);
  UrNetFt config;
  config.host = "127.0.0.1";
  config.port = server.port();
  NetFtReceiver receiver(config);
  for (int i = 0; i < 200 && receiver.counts().records < 50; ++i) std::this_thread::sleep_for(5ms);
  NetFtSample s;
  receiver.latest(s);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(s.wrench.vector[i], source.ft_raw_wrench[static_cast<std::size_t>(i)], 1e-6) << i;
  const NetFtCounts c = receiver.counts();
  EXPECT_GE(c.records, 50u);  // one per controller cycle
  EXPECT_EQ(c.malformed + c.errored + c.repeated, 0u);
}

}  // namespace
}  // namespace smp::ur
