#include "smp/trace/summary.h"

#include "smp/trace/json.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace smp {
namespace {

using json::number;

std::string quoted(const std::string& s) { return json::string(s); }

std::string vector6(const Vec6& v) {
  std::string out = "[";
  for (int i = 0; i < 6; ++i) out += (i ? ", " : "") + number(v[i]);
  return out + "]";
}

}  // namespace

RunSummary summarize(const SkillMachine& skill) {
  const SkillDefinition& d = skill.definition();
  RunSummary s;
  s.skill = d.name;
  const StateDef& final_state = d.states[skill.state()];
  s.final_state = final_state.name;
  s.result = skill.succeeded() ? "success" : "failure";
  s.reason = final_state.final ? final_state.reason : "the run's time limit ran out in state '" + final_state.name + "'";
  for (const TransitionRecord& r : skill.transitions()) {
    s.transitions.push_back({r.t, d.states[r.from].name, d.states[r.to].name,
                             d.instances[r.instance].name + "." + std::string(event_name(r.event))});
    if (r.event == Event::kGoal && d.states[r.to].final) s.goal_time_s = r.t;
  }
  return s;
}

std::string fault_reason(const FaultRecord& f, double t) {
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
  s.fault = RunSummary::Fault{fault_name(f.kind),
                              channel_name(f.channel),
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

std::string to_json(const RunSummary& s) {
  std::string j = "{\n";
  j += fmt::format("  \"skill\": {},\n  \"result\": {},\n  \"final_state\": {},\n  \"reason\": {},\n",
                   quoted(s.skill), quoted(s.result), quoted(s.final_state), quoted(s.reason));
  j += fmt::format("  \"seed\": {},\n  \"sim_time_s\": {},\n  \"wall_time_s\": {},\n", s.seed,
                   number(s.sim_time_s), number(s.wall_time_s));
  j += fmt::format("  \"goal_time_s\": {},\n", s.goal_time_s ? number(*s.goal_time_s) : "null");
  j += fmt::format("  \"seated\": {},\n", s.seated ? (*s.seated ? "true" : "false") : "null");
  j += fmt::format("  \"insertion_depth_m\": {},\n", s.insertion_depth_m ? number(*s.insertion_depth_m) : "null");
  j += fmt::format("  \"peak_force_n\": {},\n  \"transitions\": [", number(s.peak_force_n));
  for (std::size_t i = 0; i < s.transitions.size(); ++i) {
    const auto& t = s.transitions[i];
    j += fmt::format("{}\n    {{\"t\": {}, \"from\": {}, \"to\": {}, \"event\": {}}}", i ? "," : "",
                     number(t.t), quoted(t.from), quoted(t.to), quoted(t.event));
  }
  j += s.transitions.empty() ? "]" : "\n  ]";
  if (s.fault) {
    const RunSummary::Fault& f = *s.fault;
    j += fmt::format(
        ",\n  \"fault\": {{\"kind\": {}, \"channel\": {}, \"t\": {}, \"settling\": {}, \"cycle\": "
        "{}, "
        "\"value\": {}, \"limit\": {},\n    \"raw_wrench\": {}, \"wrench\": {}, \"v_ref\": {}}}",
        quoted(f.kind), quoted(f.channel), number(f.t), f.settling ? "true" : "false", f.cycle,
        number(f.value), number(f.limit), vector6(f.raw_wrench), vector6(f.wrench),
        vector6(f.v_ref));
  }
  if (s.trace)
    j += fmt::format(",\n  \"trace\": {{\"records\": {}, \"dropped\": {}}}", s.trace->records,
                     s.trace->dropped);
  if (s.realtime) {
    const RealtimeResult& r = *s.realtime;
    std::string warnings = "[";
    for (std::size_t i = 0; i < r.warnings.size(); ++i)
      warnings += (i ? ", " : "") + quoted(r.warnings[i]);
    warnings += "]";
    j += fmt::format(
        ",\n  \"realtime\": {{\"cycles\": {}, \"overruns\": {}, \"missed_periods\": {}, "
        "\"max_cycle_time_s\": {}, \"max_lateness_s\": {},\n    \"watchdog_fired\": {}, "
        "\"watchdog_cycle\": {}, \"realtime_scheduling\": {}, \"memory_locked\": {},\n    "
        "\"warnings\": {}}}",
        r.cycles, r.overruns, r.missed_periods, number(r.max_cycle_time),
        number(r.max_lateness), r.watchdog_fired ? "true" : "false",
        r.watchdog_cycle >= 0 ? std::to_string(r.watchdog_cycle) : "null",
        r.realtime_scheduling ? "true" : "false", r.memory_locked ? "true" : "false", warnings);
  }
  j += "\n}\n";
  return j;
}

void write_summary(const std::string& path, const RunSummary& s) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write " + path);
  const std::string j = to_json(s);
  std::fwrite(j.data(), 1, j.size(), f);
  std::fclose(f);
}

}  // namespace smp
