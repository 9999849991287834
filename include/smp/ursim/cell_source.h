#pragma once
// The arm behind the emulated controller: the MuJoCo cell of a world with `robot: ur5e`, stepped
// one controller cycle (2 ms) per sample, moved as the controller moves it for the program that
// runs (UR's external_control.urscript, ursim/external_control.h), and read out in UR's frames.
//  - base: the arm's DH frame 0 (the world's arm.base_position, base_yaw); flange: DH frame 6
//    (the flange's face, z out of it); TCP: the cell's tool frame, whose pose in the flange is
//    tcp_offset (constant: the grasp is below the tool point, not in it).
//  - The script's modes (SPEEDL, SPEEDJ, SERVOJ, IDLE, STOPPED) command the TCP twist or the
//    joint speeds as ursim/script_motion.h says; joint speeds reach the cell as the TCP twist
//    J(q) qd, which its resolved rate and joint servos turn back into joint motion. The other
//    modes, and no program, stop the arm as stopj(4.0) does, logged once as not emulated. The
//    e-series' joint speed limits stop what exceeds them (a protective stop, as the controller
//    does).
//  - ft_raw_wrench: the cell's sensor (its model: the world's, ur_eseries for an e-series),
//    moved to the flange's origin in the flange's axes. actual_TCP_force: the same at the TCP in
//    the base's axes, less the reading at rest when the arm came to RUNNING (the emulator's
//    stand-in for the controller's payload compensation and zero).
//  - A force at the TCP above protective_stop_force raises a protective stop (UR's "Force"
//    safety limit), latched by the controller until it is unlocked.
//  - Faults to inject (ursim/fault_plan.h) fire at their times after the program connected
//    back; each one's record says when, after it, the program last commanded motion, last
//    commanded motion that did not slow (a halt's ramp slows), and the TCP last moved.
#include <atomic>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "smp/sim/cell.h"
#include "smp/sim/world_config.h"
#include "smp/ursim/controller_state.h"
#include "smp/ursim/external_control.h"
#include "smp/ursim/fault_plan.h"
#include "smp/ursim/log.h"
#include "smp/ursim/primary_server.h"
#include "smp/ursim/script_motion.h"

namespace smp::ursim {

class Controller;

struct CellSourceConfig {
  ScriptMotionConfig motion;             // what the script's modes do (ursim/script_motion.h)
  double protective_stop_force = 150.0;  // N, |f| at the TCP (UR's default force limit)
  std::vector<InjectedFault> faults;     // injected after the program connects back
};

class CellSource final : public StateSource {
 public:
  // The world must have an arm (robot: ur5e). @throw std::invalid_argument otherwise, or what
  // sim::Cell throws for a bad world.
  CellSource(const sim::WorldConfig& world, CellSourceConfig config = {}, Log log = {});
  ~CellSource() override;

  // The controller runs `script`: UR's external control program is started against the cell
  // (its sockets connect back), anything else is logged and ignored. The controller's program
  // state follows. Any thread.
  void run_script(const Script& script, Controller& controller);

  static constexpr int kMaxCatchUpPeriods = 50;  // the most periods one late sample moves through

  // One controller cycle at controller time t: the program's command, then the cell's physics
  // through every period since the last sample (one, or the periods a late cycle skipped: the
  // arm does not wait for the controller's computer), then the state at t.
  void sample(double t, const ControllerInputs& inputs, ControllerState& state) noexcept override;

  // The cell's ground truth (any thread; the latest cycle's).
  sim::CellTruth truth() const;
  // s, the cell's physics time after the latest cycle (any thread): a period per controller
  // period, the skipped ones included.
  double physics_time() const;
  // The TCP in the flange frame (tcp_offset), as p[x, y, z, rx, ry, rz].
  Vector6 tcp_offset() const noexcept { return tcp_offset_; }
  double payload() const noexcept { return payload_; }  // kg, what the sensor carries
  // The injected faults, as far as the cycle got (any thread).
  std::vector<FaultRecord> fault_records() const;

 private:
  void inject_faults(double t, ExternalControl* program, Controller* controller) noexcept;
  Wrench faulted_reading(const Wrench& reading) noexcept;  // the sensor faults applied

  sim::WorldConfig world_;
  CellSourceConfig config_;
  Log log_;
  std::unique_ptr<sim::Cell> cell_;
  const DhArm& arm_;  // the world's arm's kinematics (sim/arm_model.h)
  Pose base_T_task_;
  Pose flange_T_tcp_;
  Vector6 tcp_offset_{};
  double payload_ = 0.0;

  // The program; replaced under the lock by run_script, read each cycle.
  mutable std::mutex program_mutex_;
  std::shared_ptr<ExternalControl> program_;
  Controller* controller_ = nullptr;

  // The cycle's thread.
  double last_sample_t_ = -1.0;  // s, the controller time of the last sample (-1: none yet)
  ScriptMotion motion_;
  Vec6 commanded_twist_base_ = Vec6::Zero();                 // the TCP's commanded twist, base axes
  double commanded_linear_ = 0.0, commanded_angular_ = 0.0;  // m/s, rad/s: the last cycle's
  Vec6 rest_wrench_ = Vec6::Zero();  // raw wrench at rest when RUNNING began, base axes
  bool was_running_ = false;
  bool warned_mode_ = false;
  const ExternalControl* timed_program_ = nullptr;  // the program whose start times the faults
  double program_start_ = -1;                       // s, controller time it connected back
  mutable std::mutex truth_mutex_;                  // guards truth_, physics_time_ and faults_
  sim::CellTruth truth_;
  double physics_time_ = 0.0;        // s
  std::vector<FaultRecord> faults_;  // one per config_.faults, sized at construction
  // Injected sensor and joint faults (the cycle's thread).
  bool ft_frozen_ = false;
  Wrench frozen_reading_, last_reading_;                            // tool frame, about the TCP
  double ft_bias_ = 0.0;                                            // N, along the TCP's z
  double ft_saturation_ = std::numeric_limits<double>::infinity();  // N, each force component
  int limit_joint_ = -1;          // the joint with an injected position limit (0-5)
  double limit_q_ = 0.0;          // rad, where it is
  double limit_direction_ = 1.0;  // the way it may not move on
};

}  // namespace smp::ursim
