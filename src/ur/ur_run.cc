#include "smp/ur/ur_run.h"

#include <fmt/format.h>

#include <algorithm>

namespace smp::ur {
namespace {

skill::SkillDefinition at_controller_period(skill::SkillDefinition skill) {
  skill.control_period = UrRobot::kPeriod;
  return skill;
}

}  // namespace

UrRun::UrRun(skill::SkillDefinition skill, const UrRobotConfig& robot)
    : robot_(robot),
      sensing_(skill.sensing),
      skill_(at_controller_period(std::move(skill))),
      cycle_(robot_, sensing_, skill_, kDefaultMaxSettle, robot.supervisor) {}

RunSummary UrRun::run(RealtimeOptions options, const Observer& observe,
                      const std::function<void(const RealtimeRunner&)>& ready) {
  double peak_force = 0.0;  // N
  options.observer = [&](const ControlCycle& c) {
    if (c.skill_started()) peak_force = std::max(peak_force, c.skill().bus().wrench.force().norm());
    if (observe) observe(c, robot_);
    if (c.ended()) robot_.halt();  // in the cycle that ended the run: the halt starts now
  };
  const double timeout = options.watchdog_timeout;
  clock_.reset();
  if (options.clock == nullptr) {
    clock_.emplace(robot_.package_counter(), robot_.package_arrival_ns(),
                   static_cast<std::int64_t>(UrRobot::kPeriod * 1e9 + 0.5));
    options.clock = &*clock_;
  }
  RealtimeRunner runner(cycle_, robot_, std::move(options));
  if (ready) ready(runner);
  const RealtimeResult r = runner.run();
  robot_.halt();  // whatever ended the run, the arm stops
  RunSummary s = summarize_realtime(cycle_, r, timeout, "the arm");
  s.sim_time_s = skill_.bus().t;
  s.wall_time_s = r.wall_time;
  s.peak_force_n = peak_force;
  return s;
}

std::vector<std::pair<std::string, const double*>> UrColumns::columns() const {
  std::vector<std::pair<std::string, const double*>> c{{"ur.timestamp", &timestamp_}};
  for (std::size_t i = 0; i < 6; ++i) c.emplace_back(fmt::format("ur.q{}", i + 1), &q_[i]);
  for (std::size_t i = 0; i < 6; ++i) c.emplace_back(fmt::format("ur.qd{}", i + 1), &qd_[i]);
  c.emplace_back("ur.robot_mode", &robot_mode_);
  c.emplace_back("ur.safety_mode", &safety_mode_);
  c.emplace_back("ur.runtime_state", &runtime_state_);
  c.emplace_back("ur.speed_scaling", &speed_scaling_);
  return c;
}

void UrColumns::update(const UrRobot& robot) noexcept {
  const UrSample& s = robot.sample();
  timestamp_ = s.timestamp;
  q_ = s.actual_q;
  qd_ = s.actual_qd;
  robot_mode_ = s.robot_mode;
  safety_mode_ = s.safety_mode;
  runtime_state_ = s.runtime_state;
  speed_scaling_ = s.speed_scaling;
}

}  // namespace smp::ur
