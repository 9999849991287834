#include "smp/ursweep/emulated_ur_trials.h"

#include <fmt/format.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <utility>

#include "smp/ur/ur_run.h"
#include "smp/ursim/emulated_cell.h"
#include "smp/ursim/netft_server.h"

namespace smp::ursweep {

ur::UrRobotConfig slot_robot(const EmulatedUrSlots& slots, int slot) {
  if (slot < 0 || slot >= EmulatedUrSlots::kMaxWorkers)
    throw std::invalid_argument(fmt::format("worker {}: the emulated controllers have slots 0-{}",
                                            slot, EmulatedUrSlots::kMaxWorkers - 1));
  ur::UrRobotConfig robot = slots.robot;
  robot.connection.host = fmt::format("127.0.0.{}", slots.first_host + slot);
  const int port = slots.first_driver_port + 10 * slot;
  robot.connection.reverse_port = port;
  robot.connection.script_sender_port = port + 1;
  robot.connection.trajectory_port = port + 2;
  robot.connection.script_command_port = port + 3;
  if (robot.link.wrench_source == ur::WrenchSource::kNetFt)
    robot.netft.host = robot.connection.host;
  return robot;
}

RunSummary run_on_emulated_ur(montecarlo::LoadedTrial& trial, const EmulatedUrSlots& slots,
                              int slot) {
  const ur::UrRobotConfig robot = slot_robot(slots, slot);
  ursim::EmulatorConfig config;
  config.host = robot.connection.host;
  config.controller.powered_on = true;
  config.controller.brakes_released = true;
  ursim::EmulatedCell cell(trial.world, {}, config);
  std::unique_ptr<ursim::NetFtServer> netft;  // the flange's sensor, where the robot reads one
  if (robot.link.wrench_source == ur::WrenchSource::kNetFt) {
    ursim::NetFtServerConfig c;
    c.host = robot.netft.host;
    c.port = static_cast<std::uint16_t>(robot.netft.port);
    c.counts_per_force = robot.netft.counts_per_force;
    c.counts_per_torque = robot.netft.counts_per_torque;
    netft = std::make_unique<ursim::NetFtServer>(cell.emulator().controller(), c);
  }
  RunSummary summary;
  try {
    ur::UrRun run(std::move(trial.skill), robot);
    RealtimeOptions options;
    options.max_time = slots.max_time;
    summary = run.run(options);
  } catch (const ur::UrConnectError& e) {
    throw std::runtime_error(fmt::format("the driver on {}: {}", robot.connection.host, e.what()));
  }  // the driver has halted the arm, stopped its program and disconnected
  netft.reset();
  cell.stop();
  const sim::CellTruth truth = cell.source().truth();
  summary.seed = trial.world.seed;
  summary.seated = truth.seated;
  summary.insertion_depth_m = truth.depth;
  return summary;
}

}  // namespace smp::ursweep
