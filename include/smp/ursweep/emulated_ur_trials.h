#pragma once
// A sweep's trials over UR's protocols in real time (`smp sweep FILE --ursim ROBOT`): each trial
// on a fresh emulated controller (ursim/emulated_cell.h) of the trial's world, its drawn values
// and seed in it, and the driver (ur/ur_run.h) running the trial's skill against it through UR's
// client library: what `smp ursim WORLD` and `smp run SKILL --robot ROBOT` do, every command and
// state on the wire (RTDE, the reverse interface, the primary interface) over loopback. Worker k
// of the sweep serves its controllers on 127.0.0.(first_host + k) and its driver listens on ports
// first_driver_port + 10 k to + 10 k + 3, so that several trials run at once on one machine,
// each needing a core in real time. The ground truth (seated, depth) is the emulated cell's when
// the driver has stopped. Setup code: strings, allocation and threads are fine here (the trace's
// recording on the cycle's thread is TraceRecorder's, real-time safe).
#include "smp/montecarlo/trial_runner.h"
#include "smp/trace/summary.h"
#include "smp/ur/ur_robot_config.h"
#include "smp/ursim/controller.h"

namespace smp::ursweep {

struct EmulatedUrSlots {
  ur::UrRobotConfig robot;        // the robot file's, but for each worker's host and ports
  int first_host = 60;            // worker k's controllers on 127.0.0.(first_host + k)
  int first_driver_port = 50500;  // worker k's driver listens on first_driver_port + 10 k ...
  double max_time = 30.0;         // s of wall-clock time per trial (the sweep's max_time)
  // Each trial's driver trace, recorded while it runs (a real-time trial over the protocols
  // cannot be run again as it ran): trace.csv and summary.json (the emulated cell's ground truth
  // in it) into trace_folder/<trial>/; empty: none. With traces_of_failures_only, a trial that
  // succeeded leaves none.
  std::string trace_folder;
  bool traces_of_failures_only = true;
  std::string robot_path;  // the robot file, named in the traces' headers
  // SCHED_FIFO priority of each emulated controller's threads (ursim::ControllerConfig), so that
  // the other trial's set-up does not starve a controller of its 2 ms; 0 normal priority.
  int emulator_fifo_priority = ursim::kControllerFifoPriority;

  static constexpr int kMaxWorkers = 64;  // 127.0.0.60 to 127.0.0.123; ports to 51133
};

// The robot configuration worker `slot` runs with. @throw std::invalid_argument for a slot
// outside 0 to kMaxWorkers - 1.
ur::UrRobotConfig slot_robot(const EmulatedUrSlots& slots, int slot);

// Runs `trial` on worker `slot` (montecarlo::TrialRunOptions::run): its emulated controller,
// powered on with the brakes released, then the driver for slots.max_time at most; the summary
// with the cell's ground truth and the trial's seed (and the trace, where slots.trace_folder
// says). @throw std::runtime_error (the trial's error) when the emulator cannot listen (a port
// in use), the driver cannot connect, or the trace cannot be written.
RunSummary run_on_emulated_ur(montecarlo::LoadedTrial& trial, const EmulatedUrSlots& slots,
                              int slot);

}  // namespace smp::ursweep
