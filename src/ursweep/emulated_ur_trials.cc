#include "smp/ursweep/emulated_ur_trials.h"

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "smp/trace/trace_header.h"
#include "smp/trace/trace_recorder.h"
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

namespace {

// The header of a trial's trace over the protocols: what ran, and where its drawn values are.
std::vector<std::string> trial_header(const montecarlo::LoadedTrial& trial,
                                      const EmulatedUrSlots& slots) {
  std::vector<std::string> h = trace_preamble();
  h.push_back(
      fmt::format("sweep-trial: {} (seed {}) over UR's protocols, real time: its drawn "
                  "values are results.csv's row; it cannot be run again as it ran",
                  trial.values.index, trial.world.seed));
  h.push_back("skill: " + trial.skill.name);
  h.push_back("world: " + trial.world_path);
  h.push_back("robot: " + slots.robot_path);
  h.push_back(fmt::format("control-period: {}", ur::UrRobot::kPeriod));
  return h;
}

}  // namespace

RunSummary run_on_emulated_ur(montecarlo::LoadedTrial& trial, const EmulatedUrSlots& slots,
                              int slot) {
  const ur::UrRobotConfig robot = slot_robot(slots, slot);
  ursim::EmulatorConfig config;
  config.host = robot.connection.host;
  config.controller.powered_on = true;
  config.controller.brakes_released = true;
  config.controller.fifo_priority = slots.emulator_fifo_priority;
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
  const std::filesystem::path folder =
      slots.trace_folder.empty()
          ? std::filesystem::path()
          : std::filesystem::path(slots.trace_folder) / fmt::format("{:03}", trial.values.index);
  std::vector<std::string> header;
  if (!folder.empty()) header = trial_header(trial, slots);
  RunSummary summary;
  std::optional<RunSummary::TraceStats> traced;  // the trace's records, where one was recorded
  bool trace_failed = false;
  try {
    ur::UrRun run(std::move(trial.skill), robot);
    ur::UrColumns columns;
    std::unique_ptr<TraceRecorder> trace;
    if (!folder.empty()) {
      std::filesystem::create_directories(folder);
      TraceRecorder::Options o;
      o.header = std::move(header);
      trace = std::make_unique<TraceRecorder>((folder / "trace.csv").string(), run.skill(),
                                              columns.columns(), std::move(o));
    }
    RealtimeOptions options;
    options.max_time = slots.max_time;
    // The trials share one process: a trial's mlockall would lock the other's set-up as it
    // runs, and its munlockall at the end unlock the other's running cycle.
    options.lock_memory = false;
    ur::UrRun::Observer observe;
    if (trace) {
      observe = [&columns, &trace](const ControlCycle& c, const ur::UrRobot& r) {
        columns.update(r);
        trace->record(c);
      };
    }
    summary = run.run(options, observe);
    if (trace) {
      trace->stop();
      traced = RunSummary::TraceStats{trace->records(), trace->dropped()};
      trace_failed = trace->write_failed();
    }
  } catch (const ur::UrConnectError& e) {
    throw std::runtime_error(fmt::format("the driver on {}: {}", robot.connection.host, e.what()));
  }  // the driver has halted the arm, stopped its program and disconnected
  netft.reset();
  cell.stop();
  const sim::CellTruth truth = cell.source().truth();
  summary.seed = trial.world.seed;
  summary.seated = truth.seated;
  summary.insertion_depth_m = truth.depth;
  if (!folder.empty()) {
    summary.trace = traced;
    if (trace_failed)
      throw std::runtime_error(fmt::format("trial {}: its trace in {} could not be written",
                                           trial.values.index, folder.string()));
    if (slots.traces_of_failures_only && summary.result == "success")
      std::filesystem::remove_all(folder);
    else
      write_summary((folder / "summary.json").string(), summary);
  }
  return summary;
}

}  // namespace smp::ursweep
