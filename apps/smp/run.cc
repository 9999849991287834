#include "run.h"

#include <fmt/format.h>

#include <csignal>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

#include "cli_support.h"
#ifdef SMP_WITH_UR
#include "run_robot.h"
#endif
#include "smp/control/realtime_runner.h"
#include "smp/report/figures.h"
#include "smp/report/live_transitions.h"
#include "smp/sim/cell_run.h"
#include "smp/sim/run_columns.h"
#include "smp/sim/run_files.h"
#include "smp/trace/summary.h"
#include "smp/trace/trace_header.h"
#include "smp/trace/trace_recorder.h"

namespace smp::cli {

namespace fs = std::filesystem;

CLI::App* add_run(CLI::App& app, RunArgs& a) {
  CLI::App* run = app.add_subcommand("run", "run a skill in the simulated cell");
  run->add_option("skill", a.skill, "skill file")->required();
  run->add_option("--world", a.world, "world file (default: worlds/<skill>.yaml)");
  run->add_option("--out", a.out, "output folder (default: runs/<timestamp>)");
  run->add_option("--seed", a.seed, "seed of the world's random streams (sensor noise)")
      ->check(whole_number(0, std::numeric_limits<std::int64_t>::max()));
  run->add_option("--set", a.sets, "skill parameter or world field: name=value");
  run->add_option("--max-time", a.max_time, "simulated time limit, s")->check(positive_seconds());
  run->add_flag("!--no-figures", a.figures, "skip the PNG figures");
  run->add_flag("--quiet", a.quiet, "print only the result line");
  run->add_flag("--realtime", a.realtime,
                "pace the run in wall-clock time on the real-time runner (SCHED_FIFO, locked "
                "memory, watchdog); --max-time is then wall-clock time");
  run->add_flag("--video", a.video,
                "also write run.mp4: the cell drawn by MuJoCo's renderer, headless (smp render)");
  add_video_options(*run, a.video_options);
#ifdef SMP_WITH_UR
  run->add_option("--robot", a.robot,
                  "a UR robot file: run on that arm, in real time at its controller's 2 ms "
                  "(docs/hardware-ur.md)");
#endif
  return run;
}

int run(const RunArgs& a) {
#ifdef SMP_WITH_UR
  if (!a.robot.empty()) return run_on_robot(a);
#endif
  const auto sets = parse_sets("run", a.sets);
  if (!sets) return 2;
  const std::optional<render::VideoOptions> video = video_options("run", a.video_options);
  if (!video) return kExitBadInput;
  sim::RunFiles files = sim::load_run_files(a.skill, a.world, skill::split_overrides(*sets));
  if (print_diagnostics(files.skill.diagnostics)) return 2;
  if (print_diagnostics(files.world->diagnostics)) return 2;
  const std::string& world_path = files.world_path;
  sim::WorldConfig& world = *files.world->world;
  if (a.seed >= 0) world.seed = static_cast<std::uint64_t>(a.seed);

  const std::string out = a.out.empty() ? default_out_folder() : a.out;
  std::unique_ptr<sim::CellRun> run;
  try {
    run = std::make_unique<sim::CellRun>(std::move(*files.skill.skill), world);
  } catch (const std::invalid_argument& e) {
    print_error("run", e.what());
    return 2;
  }
  fs::create_directories(out);
  const skill::SkillMachine& skill = run->skill();
  sim::RunColumns run_columns(world);  // ground truth, and the arm's joints with robot: puma560
  std::vector<std::pair<std::string, const double*>> extra = run_columns.columns();
  std::unique_ptr<TraceRecorder> trace;
  try {
    TraceRecorder::Options options;
    options.header = rerun_header({a.skill, world_path, world.seed, a.sets, a.max_time});
    trace = std::make_unique<TraceRecorder>((fs::path(out) / "trace.csv").string(), skill,
                                            std::move(extra), std::move(options));
  } catch (const std::exception& e) {
    print_error("run", e.what());
    return 2;
  }
  if (!a.quiet) {
    fmt::print("{} in {} (seed {}), output in {}\n", skill.definition().name, world_path,
               world.seed, out);
  }
  // The states as they happen, printed off the cycle's thread (it must not print in real time).
  std::unique_ptr<report::LiveTransitions> live;
  if (!a.quiet) live = std::make_unique<report::LiveTransitions>(skill);
  std::optional<StopSignals> signals(std::in_place);  // until summary.json is written
  const auto observe = [&](const ControlCycle& c, const sim::Cell& cell) {
    run_columns.update(c, cell);
    trace->record(c);
    if (live) live->publish(c);
  };
  RunSummary summary;
  if (!a.realtime) {
    summary = run->run(a.max_time, observe, StopSignals::flag());
  } else {
    RealtimeOptions options;
    options.max_time = a.max_time;
    options.stop = StopSignals::flag();
    summary = run->run_realtime(options, observe, [](const RealtimeRunner& runner) {
      for (const std::string& w : runner.warnings()) print_warning("run", w);
    });
  }
  if (live) live->finish();  // every state printed
  trace->stop();             // every record written and flushed
  const std::string trace_path = (fs::path(out) / "trace.csv").string();
  if (!finish_trace("run", *trace, trace_path, summary)) return kExitWriteFailed;
  write_summary((fs::path(out) / "summary.json").string(), summary);
  signals.reset();
  std::optional<Trace> recorded;  // read back for the figures and the video
  if (a.figures || a.video) {
    try {
      recorded = read_trace_thinned(trace_path, kMaxFigureRows);
    } catch (const std::exception& e) {
      print_warning("run", fmt::format("no figures or video: {}", e.what()));
    }
  }
  if (a.figures && recorded) {
    try {
      report::FigureOptions options;
      report::write_figures(*recorded, out, options);
    } catch (const report::FiguresIncomplete& e) {
      print_warning("run", fmt::format("figures: {}", e.what()));
    } catch (const std::exception& e) {
      print_warning("run", fmt::format("no figures: {}", e.what()));
    }
  }
  // The video from the trace just written: the same frames `smp render` makes of it.
  const bool video_failed =
      a.video && (!recorded || render_video("run", *recorded, (fs::path(out) / "run.mp4").string(),
                                            *video, a.quiet) != kExitSuccess);
  if (summary.realtime && !a.quiet) {
    const RealtimeResult& r = *summary.realtime;
    fmt::print(
        "  real time: {} cycles, {} overruns, {} missed periods, longest cycle {:.3f} ms, "
        "latest wake-up {:.3f} ms; {}, memory {}{}\n",
        r.cycles, r.overruns, r.missed_periods, r.max_cycle_time * 1e3, r.max_lateness * 1e3,
        r.realtime_scheduling ? "SCHED_FIFO" : "normal priority",
        r.memory_locked ? "locked" : "not locked",
        r.watchdog_fired ? fmt::format("; watchdog fired after cycle {}", r.watchdog_cycle) : "");
  }
  if (summary.fault && !a.quiet) {
    const RunSummary::Fault& f = *summary.fault;
    fmt::print("  {:8.3f} s  {}; last |f| {:.2f} N, |v_ref| {:.4f} m/s\n", f.t, summary.reason,
               Vec3(f.wrench.head<3>()).norm(), Vec3(f.v_ref.head<3>()).norm());
  }
  const double speed = run->cycle().time() / std::max(summary.wall_time_s, 1e-9);
  if (goal_outcome(summary) == GoalOutcome::kFalsePositive) {  // ground truth says otherwise
    fmt::print(
        "{}: FALSE GOAL in '{}' after {:.3f} s ({}): the skill declared success but the "
        "part is not seated, depth {:.2f} mm; peak force {:.1f} N, {:.1f}x real time\n",
        summary.skill, summary.final_state, summary.sim_time_s, summary.reason,
        *summary.insertion_depth_m * 1e3, summary.peak_force_n, speed);
    return video_failed ? kExitWriteFailed : kExitFailure;
  }
  fmt::print(
      "{}: {} in '{}' after {:.3f} s ({}); seated {}, depth {:.2f} mm, peak force {:.1f} N, "
      "{:.1f}x real time\n",
      summary.skill, summary.result, summary.final_state, summary.sim_time_s, summary.reason,
      *summary.seated ? "yes" : "no", *summary.insertion_depth_m * 1e3, summary.peak_force_n,
      speed);
  if (video_failed) return kExitWriteFailed;
  return summary.result == "success" ? 0 : 1;
}

}  // namespace smp::cli
