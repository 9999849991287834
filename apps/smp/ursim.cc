#include "ursim.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_support.h"
#include "smp/control/fifo_thread.h"
#include "smp/files/write_file.h"
#include "smp/sim/world_file.h"
#include "smp/ursim/cell_source.h"
#include "smp/ursim/emulated_cell.h"
#include "smp/ursim/fault_plan.h"
#include "smp/ursim/netft_server.h"

namespace smp::cli {

CLI::App* add_ursim(CLI::App& app, UrsimArgs& a) {
  CLI::App* c = app.add_subcommand(
      "ursim", "emulate a UR e-series controller on this computer, its arm the world's cell");
  c->add_option("world", a.world, "world file with robot: ur5e")->required();
  c->add_option("--seed", a.seed, "seed of the world's random streams (sensor noise)")
      ->check(whole_number(0, std::numeric_limits<std::int64_t>::max()));
  c->add_option("--host", a.host, "the IPv4 address to serve on (default 127.0.0.1)");
  c->add_flag("--running", a.running, "start powered on with the brakes released");
  c->add_option("--log", a.log, "write what the controller is sent and does to FILE");
  c->add_option("--truth", a.truth, "at the end, write the cell's ground truth to FILE (JSON)");
  c->add_option("--protective-stop-force", a.protective_stop_force,
                "N: a force at the TCP above it is a protective stop (default 150)")
      ->check(CLI::PositiveNumber);
  std::string kinds;
  for (const ursim::InjectedFaultKind k : ursim::injected_fault_kinds())
    kinds += (kinds.empty() ? "" : ", ") + std::string(ursim::injected_fault_name(k));
  c->add_option("--fault", a.faults,
                "KIND@SECONDS[:VALUE]: inject a fault that long after the driver's program "
                "connects back (" + kinds + "; docs/ursim.md); repeatable");
  c->add_flag("--netft", a.netft,
              "also serve an ATI Net F/T at the flange over RDT (UDP; the cell's sensor)");
  c->add_option("--netft-port", a.netft_port, "its UDP port (default 49152)")
      ->check(CLI::Range(1, 65535));
  c->add_option("--fifo-priority", a.fifo_priority,
                fmt::format("SCHED_FIFO priority of the controller's threads, above the driver's "
                            "cycle (80); 0 normal priority (default {})",
                            ursim::kControllerFifoPriority))
      ->check(CLI::Range(0, 99));
  return c;
}

int ursim(const UrsimArgs& a) {
  sim::WorldLoad world = sim::load_world_file(a.world);
  if (print_diagnostics(world.diagnostics)) return 2;
  if (a.seed >= 0) world.world->seed = static_cast<std::uint64_t>(a.seed);
  // The log: one line per event, with the wall time since the start.
  std::mutex log_mutex;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> log_file(nullptr, &std::fclose);
  if (!a.log.empty()) {
    log_file.reset(std::fopen(a.log.c_str(), "w"));
    if (!log_file) {
      print_error("ursim", fmt::format("{}: cannot write it", a.log));
      return 2;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const ursim::Log log = [&](std::string_view line) {
    std::lock_guard lock(log_mutex);
    const double t =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::FILE* out = log_file ? log_file.get() : stdout;
    fmt::print(out, "[{:9.3f}] {}\n", t, line);
    std::fflush(out);
  };

  ursim::CellSourceConfig source_config;
  source_config.protective_stop_force = a.protective_stop_force;
  for (const std::string& text : a.faults) {
    std::string why;
    const auto fault = ursim::parse_injected_fault(text, &why);
    if (!fault) {
      print_error("ursim", fmt::format("--fault {}", why));
      return 2;
    }
    source_config.faults.push_back(*fault);
  }
  ursim::EmulatorConfig config;
  config.host = a.host;
  config.controller.powered_on = a.running;
  config.controller.brakes_released = a.running;
  config.controller.fifo_priority = a.fifo_priority;
  std::optional<StopSignals> signals(std::in_place);
  std::unique_ptr<ursim::EmulatedCell> cell;
  try {
    cell =
        std::make_unique<ursim::EmulatedCell>(*world.world, std::move(source_config), config, log);
  } catch (const std::invalid_argument& e) {  // the world's (CellSource)
    print_error("ursim", fmt::format("{}: {}", a.world, e.what()));
    return 2;
  } catch (const std::exception& e) {  // a server's: its address, port and reason
    print_error("ursim", e.what());
    return 2;
  }
  ursim::Emulator& emulator = cell->emulator();
  ursim::CellSource& source = cell->source();
  std::unique_ptr<ursim::NetFtServer> netft;
  if (a.netft) {
    try {
      ursim::NetFtServerConfig nc;
      nc.host = a.host;
      nc.port = static_cast<std::uint16_t>(a.netft_port);
      netft = std::make_unique<ursim::NetFtServer>(emulator.controller(), nc, log);
    } catch (const std::exception& e) {
      print_error("ursim", e.what());
      return 2;
    }
  }
  const ursim::Vector6 tcp = source.tcp_offset();
  fmt::print(
      "smp ursim: a UR5e controller for {} on {}: RTDE {}, primary {}, dashboard {}; "
      "TCP p[{:.4f}, {:.4f}, {:.4f}, {:.4f}, {:.4f}, {:.4f}], payload {:.3f} kg; {}\n",
      a.world, a.host, emulator.rtde_port(), emulator.primary_port(), emulator.dashboard_port(),
      tcp[0], tcp[1], tcp[2], tcp[3], tcp[4], tcp[5], source.payload(),
      a.running ? "running" : "powered off (power on and brake release from the dashboard)");
  if (netft) fmt::print("smp ursim: a Net F/T on {}:{} (RDT)\n", a.host, netft->port());
  if (const int e = emulator.controller().fifo_refused(); e != 0)
    fmt::print("smp ursim: {}\n",
               fifo_refused_text(a.fifo_priority, e,
                                 "the controller's threads run at normal priority, and a driver "
                                 "on this computer may starve their 2 ms cycle"));
  std::fflush(stdout);
  while (StopSignals::signal() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  netft.reset();
  cell->stop();  // every socket closed, every thread joined
  const sim::CellTruth truth = source.truth();
  const std::vector<ursim::FaultRecord> faults = source.fault_records();
  cell.reset();
  fmt::print("smp ursim: stopped ({}); the part is {}seated, depth {:.2f} mm\n",
             StopSignals::signal() == SIGINT ? "SIGINT" : "SIGTERM", truth.seated ? "" : "not ",
             truth.depth * 1e3);
  if (!a.truth.empty()) {
    nlohmann::json j = {{"seated", truth.seated},
                        {"depth_m", truth.depth},
                        {"tilt_rad", truth.tilt},
                        {"tip_m", {truth.tip.x(), truth.tip.y(), truth.tip.z()}}};
    // Each injected fault on the controller's clock (s), and how long after it the program
    // still commanded motion, still commanded motion that did not slow, and the TCP still moved
    // (-1: not after it at all).
    nlohmann::json injected = nlohmann::json::array();
    for (const ursim::FaultRecord& r : faults) {
      const auto after = [&](double t) { return t < 0 || r.injected_at < 0 ? -1.0 : t - r.injected_at; };
      injected.push_back({{"kind", ursim::injected_fault_name(r.fault.kind)},
                          {"at_s", r.fault.at},
                          {"injected", r.injected_at >= 0},
                          {"commanded_after_s", after(r.last_commanded)},
                          {"unbraked_after_s", after(r.last_unbraked)},
                          {"moving_after_s", after(r.last_moving)}});
    }
    j["faults"] = injected;
    try {
      files::write_file_atomically(a.truth, j.dump(2) + "\n");
    } catch (const std::exception& e) {
      print_error("ursim", e.what());
      return 3;
    }
  }
  return 0;
}

}  // namespace smp::cli
