#include "smp/trace/summary.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "smp/files/write_file.h"
#include "smp/trace/json.h"

namespace smp {
namespace {

using json::Json;
using json::number;

Json vector6(const Vec6& v) {
  Json a = Json::array();
  for (int i = 0; i < 6; ++i) a.push_back(number(v[i]));
  return a;
}

Json optional_number(const std::optional<double>& v) { return v ? number(*v) : Json(); }

}  // namespace

RunSummary summarize(const skill::SkillMachine& skill) {
  const skill::SkillDefinition& d = skill.definition();
  RunSummary s;
  s.skill = d.name;
  s.insertion = d.insertion;
  const skill::StateDef& final_state = d.states[skill.state()];
  s.final_state = final_state.name;
  s.result = skill.succeeded() ? "success" : "failure";
  s.reason = final_state.final ? final_state.reason
                               : "the run's time limit ran out in state '" + final_state.name + "'";
  for (const skill::TransitionRecord& r : skill.transitions()) {
    s.transitions.push_back(
        {r.t, d.states[r.from].name, d.states[r.to].name,
         d.instances[r.instance].name + "." + std::string(event_name(r.event))});
    if (d.states[r.to].final && d.states[r.to].success) s.goal_time_s = r.t;
  }
  return s;
}

std::string fault_reason(const FaultRecord& f, double t) {
  if (f.kind == FaultKind::kRobotFault) {
    return fmt::format("supervisor fault robot_fault: the robot reported {} at t = {:.3f} s",
                       robot_fault_name(f.state.fault), t);
  }
  return fmt::format("supervisor fault {} on {} ({:.6g}{}) at t = {:.3f} s", fault_name(f.kind),
                     channel_name(f.channel), f.value,
                     f.limit != 0.0 ? fmt::format(" > {:.6g}", f.limit) : "", t);
}

RunSummary summarize(const ControlCycle& cycle) {
  RunSummary s = summarize(cycle.skill());
  const Supervisor& sup = cycle.supervisor();
  if (!sup.faulted()) return s;
  const FaultRecord& f = sup.fault();
  const bool settling = !cycle.skill_started();
  const double t = settling ? f.t : f.t - cycle.skill_start_time();
  s.result = "failure";
  s.reason = fault_reason(f, t) + (settling ? " (while settling, before the skill started)" : "");
  s.fault = RunSummary::Fault{
      fault_name(f.kind),
      f.kind == FaultKind::kRobotFault ? robot_fault_name(f.state.fault) : channel_name(f.channel),
      t,
      settling,
      f.cycle,
      f.value,
      f.limit,
      f.state.wrench.wrench.vector,
      f.conditioned.vector,
      f.v_ref.vector};
  return s;
}

std::optional<GoalOutcome> goal_outcome(const RunSummary& s) {
  if (!s.seated || !s.insertion) return std::nullopt;
  if (s.result == "success")
    return *s.seated ? GoalOutcome::kTruePositive : GoalOutcome::kFalsePositive;
  return *s.seated ? GoalOutcome::kFalseNegative : GoalOutcome::kTrueNegative;
}

std::string_view outcome_name(GoalOutcome o) {
  switch (o) {
    case GoalOutcome::kTruePositive: return "tp";
    case GoalOutcome::kFalsePositive: return "fp";
    case GoalOutcome::kTrueNegative: return "tn";
    case GoalOutcome::kFalseNegative: return "fn";
  }
  return "?";
}

std::string_view outcome_long_name(GoalOutcome o) {
  switch (o) {
    case GoalOutcome::kTruePositive: return "true_positive";
    case GoalOutcome::kFalsePositive: return "false_positive";
    case GoalOutcome::kTrueNegative: return "true_negative";
    case GoalOutcome::kFalseNegative: return "false_negative";
  }
  return "?";
}

RunSummary summarize_realtime(const ControlCycle& cycle, const RealtimeResult& r,
                              double watchdog_timeout, std::string_view what) {
  RunSummary s = summarize(cycle);
  if (r.stopped) {
    s.result = "failure";
    s.reason = "interrupted";
  } else if (r.watchdog_fired) {
    s.result = "failure";
    s.reason = fmt::format("watchdog: no cycle for {:g} s after cycle {}; {} was halted",
                           watchdog_timeout, r.watchdog_cycle, what);
  }
  s.realtime = r;
  return s;
}

std::string to_json(const RunSummary& s) {
  Json j;
  j["skill"] = s.skill;
  j["result"] = s.result;
  j["final_state"] = s.final_state;
  j["reason"] = s.reason;
  j["seed"] = s.seed;
  j["sim_time_s"] = number(s.sim_time_s);
  j["wall_time_s"] = number(s.wall_time_s);
  j["goal_time_s"] = optional_number(s.goal_time_s);
  j["seated"] = s.seated ? Json(*s.seated) : Json();
  const auto outcome = goal_outcome(s);  // the verdict against ground truth
  j["goal"] = outcome ? Json(std::string(outcome_long_name(*outcome))) : Json();
  j["insertion_depth_m"] = optional_number(s.insertion_depth_m);
  j["part_left_gripper_s"] = optional_number(s.part_left_gripper_s);
  j["peak_force_n"] = number(s.peak_force_n);
  Json& transitions = j["transitions"] = Json::array();
  for (const RunSummary::Transition& t : s.transitions)
    transitions.push_back({{"t", number(t.t)}, {"from", t.from}, {"to", t.to}, {"event", t.event}});
  if (s.fault) {
    const RunSummary::Fault& f = *s.fault;
    j["fault"] = {{"kind", f.kind},
                  {"channel", f.channel},
                  {"t", number(f.t)},
                  {"settling", f.settling},
                  {"cycle", f.cycle},
                  {"value", number(f.value)},
                  {"limit", number(f.limit)},
                  {"raw_wrench", vector6(f.raw_wrench)},
                  {"wrench", vector6(f.wrench)},
                  {"v_ref", vector6(f.v_ref)}};
  }
  if (s.trace) j["trace"] = {{"records", s.trace->records}, {"dropped", s.trace->dropped}};
  if (s.realtime) {
    const RealtimeResult& r = *s.realtime;
    j["realtime"] = {{"cycles", r.cycles},
                     {"overruns", r.overruns},
                     {"missed_periods", r.missed_periods},
                     {"max_cycle_time_s", number(r.max_cycle_time)},
                     {"max_lateness_s", number(r.max_lateness)},
                     {"watchdog_fired", r.watchdog_fired},
                     {"watchdog_cycle", r.watchdog_cycle >= 0 ? Json(r.watchdog_cycle) : Json()},
                     {"realtime_scheduling", r.realtime_scheduling},
                     {"memory_locked", r.memory_locked},
                     {"warnings", r.warnings}};
  }
  return json::text(j);
}

void write_summary(const std::string& path, const RunSummary& s) {
  files::write_file_atomically(path, to_json(s));
}

}  // namespace smp
