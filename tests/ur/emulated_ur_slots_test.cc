// ursweep::slot_robot: each worker of a sweep over UR's protocols on its own controller address
// and driver ports, so that the trials running at once never share a socket.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "smp/ursweep/emulated_ur_trials.h"

namespace smp::ursweep {
namespace {

TEST(EmulatedUrSlots, EachWorkerHasItsOwnAddressAndDriverPorts) {
  EmulatedUrSlots slots;
  slots.robot.connection.host = "10.0.0.5";  // the robot file's: replaced
  slots.robot.tool.payload_mass = 0.33;      // kg: kept
  std::set<std::string> hosts;
  std::set<int> ports;
  for (int k = 0; k < EmulatedUrSlots::kMaxWorkers; ++k) {
    const ur::UrRobotConfig r = slot_robot(slots, k);
    EXPECT_EQ(r.connection.host, "127.0.0." + std::to_string(60 + k));
    EXPECT_EQ(r.connection.reverse_port, 50500 + 10 * k);
    EXPECT_EQ(r.connection.script_sender_port, 50501 + 10 * k);
    EXPECT_EQ(r.connection.trajectory_port, 50502 + 10 * k);
    EXPECT_EQ(r.connection.script_command_port, 50503 + 10 * k);
    EXPECT_EQ(r.tool.payload_mass, 0.33);
    hosts.insert(r.connection.host);
    for (const int p : {r.connection.reverse_port, r.connection.script_sender_port,
                        r.connection.trajectory_port, r.connection.script_command_port})
      EXPECT_TRUE(ports.insert(p).second) << "port " << p << " twice";
  }
  EXPECT_EQ(hosts.size(), static_cast<std::size_t>(EmulatedUrSlots::kMaxWorkers));
  EXPECT_EQ(slot_robot(slots, EmulatedUrSlots::kMaxWorkers - 1).connection.host, "127.0.0.123");
}

TEST(EmulatedUrSlots, ANetFtIsReadFromTheWorkersOwnEmulator) {
  EmulatedUrSlots slots;
  slots.robot.link.wrench_source = ur::WrenchSource::kNetFt;
  slots.robot.netft.host = "192.168.1.1";
  slots.robot.netft.port = 49152;
  const ur::UrRobotConfig r = slot_robot(slots, 3);
  EXPECT_EQ(r.netft.host, "127.0.0.63");
  EXPECT_EQ(r.netft.port, 49152);  // UDP on the worker's own address
}

TEST(EmulatedUrSlots, AWorkerOutsideTheSlotsIsRefused) {
  const EmulatedUrSlots slots;
  EXPECT_THROW(slot_robot(slots, -1), std::invalid_argument);
  EXPECT_THROW(slot_robot(slots, EmulatedUrSlots::kMaxWorkers), std::invalid_argument);
}

}  // namespace
}  // namespace smp::ursweep
