#pragma once
// One run of a skill on a UR e-series arm: the robot connected (ur/ur_robot.h), the skill's
// cycle at the controller's period (2 ms) on the real-time runner, the watchdog halting the arm.
// What `smp run SKILL --robot FILE` does; the same cycle, supervisor and skill machine as a run in
// the cell, so a skill file written for the cell runs unchanged.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "smp/control/cycle.h"
#include "smp/control/realtime_runner.h"
#include "smp/skill/definition.h"
#include "smp/trace/summary.h"
#include "smp/ur/package_clock.h"
#include "smp/ur/ur_robot.h"

namespace smp::ur {

class UrRun {
 public:
  // The skill's control period becomes the controller's (UrRobot::kPeriod); the supervisor's
  // limits are the robot file's. @throw UrConnectError (nothing moved), or what SkillMachine
  // throws for a bad skill.
  UrRun(skill::SkillDefinition skill, const UrRobotConfig& robot);
  UrRun(const UrRun&) = delete;
  UrRun& operator=(const UrRun&) = delete;

  // Called on the cycle's thread after every cycle: must be real-time safe.
  using Observer = std::function<void(const ControlCycle&, const UrRobot&)>;

  // Runs until the skill finishes, the supervisor stops it (a limit, or a fault the robot
  // reports), options.max_time (s, wall clock) passes, *options.stop, or the watchdog. The
  // summary has the skill's result, its transitions, the fault if any, the peak |f| of the
  // conditioned wrench while the skill ran, and the runner's `realtime` part. Without
  // options.clock, each cycle is released by the controller's state package (PackageClock).
  RunSummary run(RealtimeOptions options, const Observer& observe = {},
                 const std::function<void(const RealtimeRunner&)>& ready = {});

  UrRobot& robot() noexcept { return robot_; }
  // The clock the last run() paced its cycles by, where it was the package clock.
  const PackageClock* package_clock() const noexcept {
    return clock_ ? &*clock_ : nullptr;
  }
  const skill::SkillMachine& skill() const noexcept { return skill_; }
  const ControlCycle& cycle() const noexcept { return cycle_; }

 private:
  UrRobot robot_;
  skill::SensingChain sensing_;
  skill::SkillMachine skill_;
  ControlCycle cycle_;
  std::optional<PackageClock> clock_;
};

// The trace's columns of a run on a UR arm, beside the cycle's: the controller's time, the
// joints, its modes and speed scaling. update() on the cycle's thread (copies numbers only).
class UrColumns {
 public:
  UrColumns() = default;
  std::vector<std::pair<std::string, const double*>> columns() const;
  void update(const UrRobot& robot) noexcept;

 private:
  double timestamp_ = 0.0;            // s, the controller's
  std::array<double, 6> q_{}, qd_{};  // rad, rad/s
  double robot_mode_ = 0.0, safety_mode_ = 0.0, runtime_state_ = 0.0;
  double speed_scaling_ = 1.0;  // 1
};

}  // namespace smp::ur
