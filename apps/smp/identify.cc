#include "identify.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli_support.h"
#include "smp/identify/identified_sections.h"
#include "smp/identify/sensor_fit.h"
#include "smp/identify/servo_fit.h"
#include "smp/report/response_figure.h"
#include "smp/sim/world_file.h"
#include "smp/skill/overrides.h"

namespace smp::cli {
namespace fs = std::filesystem;

CLI::App* add_identify(CLI::App& app, IdentifyArgs& a) {
  CLI::App* c =
      app.add_subcommand("identify",
                         "fit the cell's servo and sensor to a robot's identification run "
                         "(skills/identify_servo.yaml)");
  c->add_option("trace", a.trace, "trace.csv of the identification run")->required();
  c->add_option("--world", a.world,
                "the world to fit (default: the one the trace was recorded in)");
  c->add_option("--set", a.sets, "override a world field: section.field=value");
  c->add_option("--out", a.out, "folder of identified.yaml (default: the trace's)");
  c->add_option("-j,--jobs", a.jobs, "replays at once")->check(CLI::Range(1, 64));
  c->add_flag("-q,--quiet", a.quiet, "no progress line");
  c->add_flag("!--no-figures", a.figures, "no identify.png");
  return c;
}

namespace {

void print_servo(const identify::ServoFit& f) {
  const identify::ServoParameter& p = f.parameter;
  const auto v = [&](double si) { return si / p.unit_scale; };
  fmt::print("  axis  segments  {:>24}  {:>22}  cell accounts for (own fit, pooled)\n", p.field,
             "servo.dead_time");
  for (int i = 0; i < 6; ++i) {
    const identify::AxisFit& a = f.axes[i];
    if (a.segments < 2) {
      fmt::print("  {:<4}  {:>8}  not excited\n", identify::kAxisNames[i], a.segments);
      continue;
    }
    fmt::print(
        "  {:<4}  {:>8}  {:>10.4g} +- {:<7.2g} {:<3}  {:>8.4g} +- {:<6.2g} ms  {:6.2f} %, "
        "{:6.2f} %\n",
        identify::kAxisNames[i], a.segments, v(a.value), v(a.value_se), p.unit, a.dead_time * 1e3,
        a.dead_time_se * 1e3, 100.0 * a.vaf, 100.0 * a.vaf_pooled);
  }
  fmt::print("  all   {:>8}  {:>10.4g} +- {:<7.2g} {:<3}  {:>8.4g} +- {:<6.2g} ms\n",
             f.pooled_segments, v(f.value), v(f.value_se), p.unit, f.dead_time * 1e3,
             f.dead_time_se * 1e3);
}

// Each excited axis over its excitation (from 20 ms before its command first moves to 100 ms
// after it last does): commanded, measured, and the fitted cell's replay shifted by the latency;
// mm/s and mrad/s.
std::vector<report::ResponsePanel> response_panels(const identify::IdentificationTrace& id,
                                                   const identify::ServoFit& fit) {
  std::vector<report::ResponsePanel> panels;
  const auto rows = static_cast<std::ptrdiff_t>(id.rows());
  const auto lead = static_cast<std::ptrdiff_t>(std::lround(0.02 / id.period));
  const auto tail = static_cast<std::ptrdiff_t>(std::lround(0.1 / id.period));
  for (int axis = 0; axis < 6; ++axis) {
    if (fit.axes[axis].segments < 2) continue;
    std::ptrdiff_t first = -1, last = -1;
    for (std::ptrdiff_t k = 0; k < rows; ++k)
      if (id.written[k].vector[axis] != 0.0) last = k, first = first < 0 ? k : first;
    if (first < 0) continue;
    report::ResponsePanel p;
    p.title = fmt::format("{} ({})", identify::kAxisNames[axis], axis < 3 ? "mm/s" : "mrad/s");
    for (std::ptrdiff_t k = std::max<std::ptrdiff_t>(0, first - lead);
         k < std::min(rows, last + tail); ++k) {
      const std::ptrdiff_t shifted = std::max<std::ptrdiff_t>(0, k - fit.shift);
      p.t.push_back(id.t[k] - id.t[0]);
      p.commanded.push_back(1e3 * id.written[k].vector[axis]);
      p.measured.push_back(1e3 * id.measured[k].vector[axis]);
      p.model.push_back(1e3 * fit.replay.twist[shifted].vector[axis]);
    }
    panels.push_back(std::move(p));
  }
  return panels;
}

void print_sensor(const identify::SensorFit& s) {
  fmt::print("  sensor: {} samples at rest over {:.3f} s, {:.4g} Hz\n", s.samples, s.duration,
             s.sample_rate);
  constexpr const char* kChannels[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  for (int c = 0; c < 6; ++c) {
    const char* unit = c < 3 ? "N" : "N m";
    fmt::print("  {}  noise_std {:9.4g} +- {:<8.2g} {:<3}  bias {:9.4g} +- {:<8.2g} {}\n",
               kChannels[c], s.noise_std[c], s.noise_se[c], unit, s.bias[c], s.bias_se[c], unit);
  }
}

}  // namespace

int identify(const IdentifyArgs& a) {
  const auto sets = parse_sets("identify", a.sets);
  if (!sets) return kExitBadInput;
  const Trace trace = read_trace(a.trace, TraceRows::kAll);
  warn_if_last_row_cut("identify", trace);
  const identify::IdentificationTrace id = identify::identification_trace(trace);
  const std::vector<skill::Override> world_sets = skill::split_overrides(*sets).world;
  if (a.world.empty() && !world_sets.empty()) {
    print_error("identify", "--set needs --world: the trace's own world is fitted as recorded");
    return kExitBadInput;
  }
  const sim::WorldLoad w =
      a.world.empty() ? sim::world_of_trace(trace) : sim::load_world_file(a.world, world_sets);
  if (print_diagnostics(w.diagnostics)) return kExitBadInput;
  const std::string world_name = a.world.empty() ? "the trace's world" : a.world;
  fmt::print("{}: {} rows at {:.3f} ms, {} state visits; fitting {}\n", a.trace, id.rows(),
             id.period * 1e3, id.visits.size(), world_name);

  identify::FitOptions options;
  options.threads = a.jobs;
  if (!a.quiet)
    options.progress = [](int done, int total) {
      std::fprintf(stderr, "\r  replays %d/%d", done, total);
      if (done == total) std::fprintf(stderr, "\n");
    };
  const identify::ServoFit servo = identify::fit_servo(*w.world, id, options);
  print_servo(servo);
  std::string why;
  const std::optional<identify::SensorFit> sensor = identify::fit_sensor(id, servo.replay, &why);
  if (sensor) {
    print_sensor(*sensor);
  } else {
    print_warning("identify", "sensor not fitted: " + why);
  }
  for (const std::string& warning : servo.warnings) print_warning("identify", warning);

  const fs::path out = a.out.empty() ? fs::path(a.trace).parent_path() : fs::path(a.out);
  if (!out.empty()) fs::create_directories(out);
  const std::string path = (out / "identified.yaml").string();
  write_file(path, identify::identified_sections(
                       servo, sensor,
                       fmt::format("smp identify {}: {} fitted to this run", a.trace, world_name)));
  const std::string json_path = (out / "identify.json").string();
  write_file(json_path, json::text(identify::identified_json(servo, sensor)));
  if (a.figures) {
    const identify::ServoParameter& par = servo.parameter;
    const std::string fitted =
        fmt::format("{} = {:.4g} {}, servo.dead_time = {:.4g} ms", par.field,
                    servo.value / par.unit_scale, par.unit, servo.dead_time * 1e3);
    const std::string png = (out / "identify.png").string();
    try {
      report::draw_responses(
          response_panels(id, servo),
          fmt::format("{}: the robot and the cell fitted to it ({})", a.trace, fitted),
          "the fitted cell", png);
      fmt::print("figure: {}\n", png);
    } catch (const std::runtime_error& e) {
      print_warning("identify", fmt::format("no figure: {}", e.what()));
    }
  }
  std::string set_line;
  for (const std::string& o : identify::identified_overrides(servo))
    set_line += fmt::format(" --set '{}'", o);
  fmt::print("written: {}, {}\nthe servo as overrides:{}\n", path, json_path, set_line);
  return kExitSuccess;
}

}  // namespace smp::cli
