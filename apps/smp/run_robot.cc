#include "run_robot.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "cli_support.h"
#include "smp/control/fifo_thread.h"
#include "smp/report/figures.h"
#include "smp/report/live_transitions.h"
#include "smp/skill/overrides.h"
#include "smp/trace/summary.h"
#include "smp/trace/trace_header.h"
#include "smp/trace/trace_recorder.h"
#include "smp/ur/robot_file.h"
#include "smp/ur/ur_run.h"

namespace smp::cli {

namespace fs = std::filesystem;

int run_on_robot(const RunArgs& a) {
  const auto sets = parse_sets("run", a.sets);
  if (!sets) return 2;
  const skill::SplitOverrides split = skill::split_overrides(*sets);
  if (!split.world.empty()) {
    print_error("run", fmt::format("--set {}: with --robot there is no world file to set it in "
                                   "(the robot file's fields are set in the file)",
                                   split.world.front().name));
    return 2;
  }
  if (!a.world.empty() || a.seed >= 0 || a.video) {
    print_error("run", "--robot runs on the arm: --world, --seed and --video are for the cell");
    return 2;
  }
  skill::SkillLoad skill = skill::load_skill_file(a.skill, split.skill);
  if (print_diagnostics(skill.diagnostics)) return 2;
  ur::RobotLoad robot = ur::load_robot_file(a.robot);
  if (print_diagnostics(robot.diagnostics)) return 2;
  const double period = skill.skill->control_period;  // s, as the skill file has it
  ur::quiet_client_library();                         // its INFO lines are not the run's

  const std::string out = a.out.empty() ? default_out_folder() : a.out;
  std::unique_ptr<ur::UrRun> run;
  try {
    run = std::make_unique<ur::UrRun>(std::move(*skill.skill), *robot.robot);
  } catch (const ur::UrConnectError& e) {
    print_error("run", fmt::format("{}: {}", a.robot, e.what()));
    return 2;
  } catch (const std::invalid_argument& e) {
    print_error("run", e.what());
    return 2;
  }
  if (const int e = run->robot().state_thread_fifo_refused(); e != 0)
    print_warning("run", fifo_refused_text(ur::UrRobot::kStateThreadPriority, e,
                                           "the driver's state thread runs at normal priority, "
                                           "and other work on these cores can delay a state past "
                                           "its cycle (stale_state)"));
  fs::create_directories(out);
  const skill::SkillMachine& machine = run->skill();
  ur::UrColumns columns;
  std::unique_ptr<TraceRecorder> trace;
  try {
    TraceRecorder::Options options;
    options.header = robot_run_header({a.skill, a.robot, a.sets, a.max_time, ur::UrRobot::kPeriod});
    trace = std::make_unique<TraceRecorder>((fs::path(out) / "trace.csv").string(), machine,
                                            columns.columns(), std::move(options));
  } catch (const std::exception& e) {
    print_error("run", e.what());
    return 2;
  }
  if (!a.quiet) {
    fmt::print("{} on {} ({}), output in {}\n", machine.definition().name,
               robot.robot->name.empty() ? a.robot : robot.robot->name,
               robot.robot->connection.host, out);
    if (std::abs(period - ur::UrRobot::kPeriod) > 1e-12)
      fmt::print("  the skill's control period {:g} ms runs at the controller's {:g} ms\n",
                 period * 1e3, ur::UrRobot::kPeriod * 1e3);
  }
  std::unique_ptr<report::LiveTransitions> live;
  if (!a.quiet) live = std::make_unique<report::LiveTransitions>(machine);
  std::optional<StopSignals> signals(std::in_place);
  RealtimeOptions options;
  options.max_time = a.max_time;
  options.stop = StopSignals::flag();
  RunSummary summary = run->run(
      options,
      [&](const ControlCycle& c, const ur::UrRobot& r) {
        columns.update(r);
        trace->record(c);
        if (live) live->publish(c);
      },
      [](const RealtimeRunner& runner) {
        for (const std::string& w : runner.warnings()) print_warning("run", w);
      });
  if (live) live->finish();
  trace->stop();
  const std::string trace_path = (fs::path(out) / "trace.csv").string();
  if (!finish_trace("run", *trace, trace_path, summary)) return kExitWriteFailed;
  write_summary((fs::path(out) / "summary.json").string(), summary);
  signals.reset();
  if (a.figures) {
    try {
      report::write_figures(read_trace_thinned(trace_path, kMaxFigureRows), out,
                            report::FigureOptions{});
    } catch (const report::FiguresIncomplete& e) {
      print_warning("run", fmt::format("figures: {}", e.what()));
    } catch (const std::exception& e) {
      print_warning("run", fmt::format("no figures: {}", e.what()));
    }
  }
  if (summary.realtime && !a.quiet) {
    const RealtimeResult& r = *summary.realtime;
    const ur::LatencyHistogram& l = run->robot().command_latency();
    fmt::print(
        "  real time: {} cycles, {} overruns, {} missed periods, longest cycle {:.3f} ms; "
        "{} RTDE packages, {} cycles on a repeated state; state to command p50 {:.3f} ms, "
        "p99 {:.3f} ms, p99.9 {:.3f} ms\n",
        r.cycles, r.overruns, r.missed_periods, r.max_cycle_time * 1e3, run->robot().packages(),
        run->robot().repeated_states(), l.quantile(0.5) * 1e3, l.quantile(0.99) * 1e3,
        l.quantile(0.999) * 1e3);
    if (const ur::NetFtReceiver* netft = run->robot().netft()) {
      const ur::NetFtCounts n = netft->counts();
      fmt::print("  Net F/T at {}:{}: {} records, {} lost, {} repeated or old, {} malformed, {} "
                 "with an error status\n",
                 netft->config().host, netft->config().port, n.records, n.lost, n.repeated,
                 n.malformed, n.errored);
    }
    if (const ur::PackageClock* clock = run->package_clock())
      fmt::print("  paced by the controller: {} cycles released by a state package, {} at the end "
                 "of their half-period window without one\n",
                 clock->by_package(), clock->by_window());
  }
  fmt::print("{}: {} in '{}' after {:.3f} s ({}); peak force {:.1f} N\n", summary.skill,
             summary.result, summary.final_state, summary.sim_time_s, summary.reason,
             summary.peak_force_n);
  return summary.result == "success" ? 0 : 1;
}

}  // namespace smp::cli
