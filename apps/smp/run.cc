#include "run.h"

#include <fmt/format.h>

#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>

#include "smp/control/realtime_runner.h"
#include "smp/report/figures.h"
#include "smp/report/live_transitions.h"
#include "smp/sim/cell_run.h"
#include "smp/sim/world_file.h"
#include "smp/skill/loader.h"
#include "smp/trace/summary.h"
#include "smp/trace/trace_header.h"
#include "smp/trace/trace_recorder.h"

namespace smp::cli {
namespace {

namespace fs = std::filesystem;

// The signal (SIGINT, SIGTERM) that asked the run to stop at the next cycle boundary; 0: none.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int sig) { stop_signal = sig; }

// Catches SIGINT and SIGTERM while it lives; the previous handlers come back after it.
struct StopSignals {
  using Handler = void (*)(int);
  Handler old_int, old_term;
  StopSignals()
      : old_int(std::signal(SIGINT, on_stop_signal)),
        old_term(std::signal(SIGTERM, on_stop_signal)) {}
  ~StopSignals() {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
  }
};

std::string default_out() {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return (fs::path("runs") / stamp).string();
}

}  // namespace

std::string default_world(const std::string& skill_path, const std::string& skill_name) {
  return (fs::path(skill_path).parent_path().parent_path() / "worlds" / (skill_name + ".yaml")).string();
}

namespace {

bool print_errors(const Diagnostics& d) {
  for (const Diagnostic& m : d.all()) fmt::print(stderr, "{}\n", m.text());
  return d.has_errors();
}

}  // namespace

CLI::App* add_run(CLI::App& app, RunArgs& a) {
  CLI::App* run = app.add_subcommand("run", "run a skill in the simulated cell");
  run->add_option("skill", a.skill, "skill file")->required();
  run->add_option("--world", a.world, "world file (default: worlds/<skill>.yaml)");
  run->add_option("--out", a.out, "output folder (default: runs/<timestamp>)");
  run->add_option("--seed", a.seed, "seed of the world's random streams (sensor noise)");
  run->add_option("--set", a.sets, "skill parameter or world field: name=value");
  run->add_option("--max-time", a.max_time, "simulated time limit, s");
  run->add_flag("!--no-figures", a.figures, "skip the PNG figures");
  run->add_flag("--quiet", a.quiet, "print only the result line");
  run->add_flag("--realtime", a.realtime,
                "pace the run in wall-clock time on the real-time runner (SCHED_FIFO, locked "
                "memory, watchdog); --max-time is then wall-clock time");
  return run;
}

int run(const RunArgs& a) {
  std::vector<Override> skill_sets, world_sets;
  for (const std::string& s : a.sets) {
    const auto o = parse_override(s);
    if (!o) {
      fmt::print(stderr, "smp run: error: --set expects name=value, got '{}'\n", s);
      return 2;
    }
    (o->name.find('.') != std::string::npos ? world_sets : skill_sets).push_back(*o);
  }
  LoadResult loaded = load_skill_file(a.skill, skill_sets);
  if (print_errors(loaded.diagnostics)) return 2;
  SkillDefinition def = std::move(*loaded.skill);

  const std::string world_path = !a.world.empty() ? a.world : default_world(a.skill, def.name);
  sim::WorldLoad world = sim::load_world_file(world_path, world_sets);
  if (print_errors(world.diagnostics)) return 2;
  if (a.seed >= 0) world.world->seed = static_cast<std::uint64_t>(a.seed);

  const std::string out = a.out.empty() ? default_out() : a.out;
  std::unique_ptr<sim::CellRun> run;
  try {
    run = std::make_unique<sim::CellRun>(std::move(def), *world.world);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "smp run: error: {}\n", e.what());
    return 2;
  }
  fs::create_directories(out);
  const SkillMachine& skill = run->skill();
  double depth = 0.0, seated = 0.0;  // m, 0/1: ground truth columns of the trace
  Vec3 tip = Vec3::Zero();           // m, the plug's tip in the receptacle's frame
  double yaw = 0.0, tilt = 0.0;      // rad, its yaw about the receptacle's z and its tilt
  std::unique_ptr<TraceRecorder> trace;
  try {
    TraceRecorder::Options options;
    options.header = rerun_header({a.skill, world_path, world.world->seed, a.sets, a.max_time});
    trace = std::make_unique<TraceRecorder>((fs::path(out) / "trace.csv").string(), skill,
                                            std::vector<std::pair<std::string, const double*>>{
                                                {"truth.depth", &depth},
                                                {"truth.seated", &seated},
                                                {"truth.x", &tip.x()},
                                                {"truth.y", &tip.y()},
                                                {"truth.z", &tip.z()},
                                                {"truth.yaw", &yaw},
                                                {"truth.tilt", &tilt}},
                                            std::move(options));
  } catch (const std::exception& e) {
    fmt::print(stderr, "smp run: error: {}\n", e.what());
    return 2;
  }
  if (!a.quiet) {
    fmt::print("{} in {} (seed {}), output in {}\n", skill.definition().name, world_path,
               world.world->seed, out);
  }
  // The states as they happen, printed off the cycle's thread (it must not print in real time).
  std::unique_ptr<LiveTransitions> live;
  if (!a.quiet) live = std::make_unique<LiveTransitions>(skill);
  std::optional<StopSignals> signals(std::in_place);  // until summary.json is written
  stop_signal = 0;
  const auto observe = [&](const ControlCycle& c, const sim::Cell& cell) {
    depth = cell.insertion_depth();
    seated = cell.seated() ? 1.0 : 0.0;
    const Pose& receptacle = cell.layout().task_T_receptacle;
    const Pose part = cell.part_pose();
    tip = receptacle.orientation.conjugate() * (part.position - receptacle.position);
    const Vec3 x_axis = receptacle.orientation.conjugate() * (part.orientation * Vec3::UnitX());
    yaw = std::atan2(x_axis.y(), x_axis.x());
    tilt = cell.tilt();
    trace->record(c);
    if (live) live->publish(c);
  };
  RunSummary summary;
  if (!a.realtime) {
    summary = run->run(a.max_time, observe, &stop_signal);
  } else {
    RealtimeOptions options;
    options.max_time = a.max_time;
    options.stop = &stop_signal;
    summary = run->run_realtime(options, observe, [](const RealtimeRunner& runner) {
      for (const std::string& w : runner.warnings())
        fmt::print(stderr, "smp run: warning: {}\n", w);
    });
  }
  if (live) live->finish();  // every state printed
  trace->stop();  // every record written and flushed
  // CellRun stopped the run: say by what.
  if (stop_signal != 0 && summary.reason == "interrupted")
    summary.reason = stop_signal == SIGINT ? "interrupted (SIGINT)" : "interrupted (SIGTERM)";
  summary.trace = RunSummary::TraceStats{trace->records(), trace->dropped()};
  if (trace->dropped() > 0) {
    fmt::print(stderr, "smp run: warning: the trace lost {} of {} records (its ring was full)\n",
               trace->dropped(), trace->records());
  }
  if (trace->write_failed()) fmt::print(stderr, "smp run: warning: writing the trace failed\n");
  write_summary((fs::path(out) / "summary.json").string(), summary);
  signals.reset();
  if (a.figures) {
    try {
      FigureOptions options;
      write_figures(read_trace((fs::path(out) / "trace.csv").string()), out, options);
    } catch (const std::exception& e) {
      fmt::print(stderr, "smp run: warning: no figures: {}\n", e.what());
    }
  }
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
  fmt::print("{}: {} in '{}' after {:.3f} s ({}); seated {}, depth {:.2f} mm, peak force {:.1f} N, "
             "{:.1f}x real time\n",
             summary.skill, summary.result, summary.final_state, summary.sim_time_s, summary.reason,
             *summary.seated ? "yes" : "no", *summary.insertion_depth_m * 1e3, summary.peak_force_n,
             run->cycle().time() / std::max(summary.wall_time_s, 1e-9));
  return summary.result == "success" ? 0 : 1;
}

}  // namespace smp::cli
