#pragma once
// `smp ursim WORLD [--seed N] [--host ADDRESS] [--running] [--log FILE] [--truth FILE]`: a UR
// e-series controller emulator on this computer (docs/ursim.md): RTDE (30004), the primary
// interface (30001) and the dashboard server (29999) on ADDRESS (default 127.0.0.1), the arm the
// world's MuJoCo cell with robot: ur5e, paced to the wall clock at 500 Hz; the script the driver
// sends (UR's external_control.urscript) is run against it. Until SIGINT or SIGTERM; it then writes
// the cell's ground truth (seated, depth) to --truth as JSON. --running starts the arm powered
// on with its brakes released (else POWER_OFF, as a controller boots: the dashboard's power on
// and brake release bring it up). --fault KIND@SECONDS (repeatable) injects a fault that many
// seconds after the driver's program connects back (ursim/fault_plan.h); the truth file then
// says when the program last commanded motion and the TCP last moved after each. Built where
// UR's client library is (SMP_WITH_UR). --netft also serves an emulated ATI Net F/T at the
// flange over RDT (UDP --netft-port, default 49152; ursim/netft_server.h). The controller's
// threads run at SCHED_FIFO --fifo-priority (default 90, 0 normal priority) where granted.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "smp/ursim/controller.h"

namespace smp::cli {

struct UrsimArgs {
  std::string world;
  std::int64_t seed = -1;  // -1: the world file's
  std::string host = "127.0.0.1";
  bool running = false;
  std::string log;                       // empty: the console
  std::string truth;                     // empty: none written
  double protective_stop_force = 150.0;  // N
  std::vector<std::string> faults;       // KIND@SECONDS each
  bool netft = false;                    // also an emulated ATI Net F/T on the host
  int netft_port = 49152;
  int fifo_priority = ursim::kControllerFifoPriority;  // of the controller's threads; 0 normal
};

CLI::App* add_ursim(CLI::App& app, UrsimArgs& args);
int ursim(const UrsimArgs& args);

}  // namespace smp::cli
