#pragma once
// The emulated controller's core, shared by its servers: a 500 Hz cycle on a thread of its own,
// paced by the wall clock, that fills one ControllerState per cycle (the modes here, the motion
// from a StateSource) and publishes it to every RTDE session; the robot's power and brake state
// machine (POWER_OFF -> power on -> IDLE -> brake release -> RUNNING, each after a configured
// delay); the loaded program; the inputs RTDE clients write; which input variables a client
// holds. Thread-safe: every public call may come from any server thread.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "smp/ursim/controller_state.h"
#include "smp/ursim/rtde_shaper.h"

namespace smp::ursim {

struct ControllerConfig {
  double uptime = 60.0;             // s, the controller time at start (a controller up for a
                                    // minute; UR's RTDE client reads 2 s of packages from one
                                    // that has been up less than 40 s)
  double power_on_time = 0.5;       // s, from "power on" to IDLE (POWER_ON meanwhile)
  double brake_release_time = 0.5;  // s, from "brake release" to RUNNING (IDLE meanwhile)
  bool powered_on = false;          // start in IDLE instead of POWER_OFF
  bool brakes_released = false;     // start in RUNNING (with powered_on)
  // SCHED_FIFO priority (1-99) of the controller's cycle, its RTDE senders and the program's
  // reader (control/fifo_thread.h); 0 normal priority. Refused without CAP_SYS_NICE:
  // Controller::fifo_refused() then says so.
  int fifo_priority = 0;
};

// The SCHED_FIFO priority `smp ursim` and a sweep's emulated controllers ask for: above the
// driver's cycle (RealtimeOptions::priority, 80), below UR's library's RTDE reader (99).
inline constexpr int kControllerFifoPriority = 90;

// Where a program loaded and played through the dashboard stands.
struct ProgramStatus {
  std::string loaded;  // the file name as loaded ("" none)
  RuntimeState state = RuntimeState::kStopped;
};

class Controller {
 public:
  // Starts the cycle thread. The source is called from it until the destructor returns.
  Controller(StateSource& source, ControllerConfig config = {});
  ~Controller();  // stops and joins the cycle thread
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  // The cycle: waits (at most `timeout_s`) for a cycle after `after_cycle`, copies its state.
  // Returns the cycle's number (1 for the first period, then one more per period of the
  // controller's clock, skipped periods included), or `after_cycle` on a timeout or stop.
  // No allocation.
  std::uint64_t wait_cycle(std::uint64_t after_cycle, double timeout_s,
                           ControllerState& state) noexcept;
  std::uint64_t latest(ControllerState& state) const noexcept;  // the last cycle's state
  double time() const noexcept;                                 // s, the last cycle's time

  // Power and brakes, as the dashboard and primary interface command them. Each returns false
  // (and changes nothing) where the real controller refuses.
  bool power_on() noexcept;       // from POWER_OFF
  bool power_off() noexcept;      // from any powered mode
  bool brake_release() noexcept;  // from IDLE (or while powering on)
  bool unlock_protective_stop() noexcept;
  void protective_stop() noexcept;  // raised, latched until unlocked
  // The safety system's emergency stop: the arm stopped and powered off, the program stopped;
  // latched (the emulator has no button to release).
  void emergency_stop() noexcept;
  RobotMode robot_mode() const noexcept;
  SafetyMode safety_mode() const noexcept;

  // The program (dashboard load/play/pause/stop).
  void load_program(const std::string& name);
  bool play() noexcept;   // a program loaded and the robot RUNNING
  bool pause() noexcept;  // playing
  bool stop() noexcept;   // always stops; false when nothing was playing or paused
  ProgramStatus program() const;

  // RTDE inputs: a writer changes them under the lock; a copy is taken each cycle.
  template <typename F>
  void write_inputs(F&& change) {
    std::lock_guard lock(inputs_mutex_);
    change(inputs_);
    ++inputs_.writes;
  }
  ControllerInputs inputs() const noexcept;

  // The RTDE link's faults (ursim/fault_plan.h), read by every RTDE session: silent, it sends no
  // data packages; each drop closes the sessions open at that time.
  void silence_rtde() noexcept { rtde_silent_.store(true); }
  // Drops, repeats or delays (ursim/rtde_shaper.h) for every session from now on.
  void impair_rtde(const RtdeImpairment& impairment) {
    std::lock_guard lock(impairment_mutex_);
    impairment_ = impairment;
  }
  RtdeImpairment rtde_impairment() const {
    std::lock_guard lock(impairment_mutex_);
    return impairment_;
  }
  void drop_rtde_clients() noexcept { rtde_drops_.fetch_add(1); }
  bool rtde_silent() const noexcept { return rtde_silent_.load(); }
  int fifo_priority() const noexcept { return config_.fifo_priority; }
  // The error with which SCHED_FIFO was refused to the cycle's thread (0: granted, or not asked).
  int fifo_refused() const noexcept { return fifo_refused_; }
  std::uint64_t rtde_drops() const noexcept { return rtde_drops_.load(); }

 private:
  void run() noexcept;
  void fill_modes(double t, ControllerState& state) noexcept;

  StateSource& source_;
  ControllerConfig config_;

  mutable std::mutex mode_mutex_;
  RobotMode mode_ = RobotMode::kPowerOff;
  RobotMode mode_target_ = RobotMode::kPowerOff;  // where a transition in progress ends
  double transition_at_ = 0.0;                    // s, controller time it completes
  bool protective_stop_ = false;                  // latched until unlocked
  bool emergency_stop_ = false;                   // latched
  ProgramStatus program_;

  mutable std::mutex inputs_mutex_;
  ControllerInputs inputs_;

  mutable std::mutex state_mutex_;
  std::condition_variable cycle_cv_;
  ControllerState published_;
  std::uint64_t cycle_ = 0;
  std::atomic<double> time_{0.0};

  std::atomic<bool> rtde_silent_{false};
  mutable std::mutex impairment_mutex_;
  RtdeImpairment impairment_;
  std::atomic<std::uint64_t> rtde_drops_{0};

  int fifo_refused_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace smp::ursim
