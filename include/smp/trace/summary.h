#pragma once
// summary.json of a run: the result and what it is measured by (docs/results.md explains it).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "smp/control/cycle.h"
#include "smp/control/realtime_runner.h"
#include "smp/skill/machine.h"

namespace smp {

struct RunSummary {
  std::string skill;
  std::string result;  // "success" or "failure"
  std::string final_state;
  std::string reason;
  std::uint64_t seed = 0;
  double sim_time_s = 0.0;  // simulated, from the skill's start
  double wall_time_s = 0.0;
  // When the skill declared success (entered a final success state), by whatever event: a
  // correlation's goal, a distance limit, a timeout.
  std::optional<double> goal_time_s;
  bool insertion = true;  // the skill's settings.insertion: its success claims the part seated
  std::optional<bool> seated;                 // ground truth, when the world knows it
  std::optional<double> insertion_depth_m;    // ground truth
  std::optional<double> part_left_gripper_s;  // ground truth: when the part slid out of the jaws
  double peak_force_n = 0.0;                  // largest |f| of the conditioned wrench
  struct Transition {
    double t;
    std::string from, to, event;
  };
  std::vector<Transition> transitions;
  // What the supervisor tripped on, when it stopped the run (control/supervisor.h).
  struct Fault {
    std::string kind;     // fault_name(): "force_limit", ...
    std::string channel;  // channel_name(): "wrench.|f|", "raw.fz", ...
    double t = 0.0;  // s, from the skill's start as the transitions (from the cycle's if settling)
    bool settling = false;   // it tripped before the skill started
    std::int64_t cycle = 0;  // of the control cycle, counted from its start (settling included)
    double value = 0.0;      // what tripped (NaN is written as null)
    double limit = 0.0;      // the limit it passed
    Vec6 raw_wrench = Vec6::Zero();  // N, N m: the last sensor reading
    Vec6 wrench = Vec6::Zero();      // N, N m: the last conditioned wrench
    Vec6 v_ref = Vec6::Zero();       // m/s, rad/s: the skill's last v_ref
  };
  std::optional<Fault> fault;
  // The trace's records (one per skill cycle) and those a full ring lost (trace_recorder.h).
  struct TraceStats {
    std::uint64_t records = 0;
    std::uint64_t dropped = 0;
  };
  std::optional<TraceStats> trace;
  // What the real-time runner measured, for a run paced in wall-clock time on it; absent for a
  // lockstep run. JSON: its counts, times (s), watchdog and scheduling fields and warnings.
  std::optional<RealtimeResult> realtime;
};

// The goal detection against ground truth. Positive: the skill declared its goal (ended in a
// success state); true: the simulator says the part is seated at the end of the run (which a
// goal ends). A false positive is a goal declared with the part not seated: a FALSE GOAL.
enum class GoalOutcome { kTruePositive, kFalsePositive, kTrueNegative, kFalseNegative };
// Empty when the run has no ground truth (a robot, not the simulated cell), or its skill inserts
// nothing (settings.insertion false).
std::optional<GoalOutcome> goal_outcome(const RunSummary& s);
std::string_view outcome_name(GoalOutcome o);       // "tp", "fp", "tn", "fn"
std::string_view outcome_long_name(GoalOutcome o);  // "true_positive", "false_positive", ...

// One line: "supervisor fault force_limit on wrench.|f| (52.1 > 50) at t = 3.214 s", t in s.
std::string fault_reason(const FaultRecord& f, double t);

// Fills the skill's part of a summary from a finished (or stopped) machine.
RunSummary summarize(const skill::SkillMachine& skill);
// The same, and when the supervisor stopped the cycle: result "failure", the fault's reason and
// its record.
RunSummary summarize(const ControlCycle& cycle);
// A run on the real-time runner (control/realtime_runner.h), summarized: summarize(cycle), then
// a stop (SIGINT/SIGTERM, request_stop) is the failure "interrupted" and a watchdog halt the
// failure "watchdog: no cycle for T s after cycle N; <what> was halted"; the runner's result in
// `realtime`. `what`: "the cell", "the arm".
RunSummary summarize_realtime(const ControlCycle& cycle, const RealtimeResult& r,
                              double watchdog_timeout, std::string_view what);
std::string to_json(const RunSummary& s);
void write_summary(const std::string& path, const RunSummary& s);  // @throw std::runtime_error

}  // namespace smp
