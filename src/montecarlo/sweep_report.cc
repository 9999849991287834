#include "smp/montecarlo/sweep_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "smp/montecarlo/results_columns.h"
#include "smp/montecarlo/sweep_sensitivity.h"
#include "smp/report/gnuplot.h"
#include "smp/trace/json.h"
#include "smp/trace/trace_header.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;
using json::number;  // null when not finite

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : ""; }

bool succeeded(const TrialResult& r) { return r.error.empty() && r.summary.result == "success"; }

// Trial values of one parameter in its unit (NaN: not a number).
double shown(const SweepDefinition& s, const TrialResult& r, std::size_t j) {
  return r.values.numbers[j] / s.parameters[j].distribution.unit_scale;
}

json::Json stats_json(const std::vector<double>& v) {
  const double max = v.empty() ? NAN : *std::max_element(v.begin(), v.end());
  return {{"median", number(quantile(v, 0.5))},
          {"p95", number(quantile(v, 0.95))},
          {"max", number(max)}};
}

json::Json interval_json(const Interval& i) {
  return json::Json::array({number(i.low), number(i.high)});
}

double ratio(std::size_t part, std::size_t whole) {  // NaN (written null) when whole is 0
  return whole ? static_cast<double>(part) / static_cast<double>(whole) : NAN;
}

}  // namespace

GoalOutcome goal_outcome(const TrialResult& r) {
  const bool goal = succeeded(r);
  const bool seated = r.error.empty() && r.summary.seated.value_or(false);
  if (goal) return seated ? GoalOutcome::kTruePositive : GoalOutcome::kFalsePositive;
  return seated ? GoalOutcome::kFalseNegative : GoalOutcome::kTrueNegative;
}

std::vector<SuccessBin> success_by_parameter(const SweepDefinition& sweep,
                                             const std::vector<TrialResult>& results,
                                             std::size_t j, std::size_t max_bins) {
  const Distribution& d = sweep.parameters.at(j).distribution;
  std::vector<SuccessBin> bins;
  const auto close = [](SuccessBin& b) { b.wilson = wilson_interval(b.successes, b.trials); };
  if (d.kind == DistributionKind::kGrid || d.kind == DistributionKind::kFixed) {
    for (std::size_t k = 0; k < d.values.size(); ++k) {
      SuccessBin b;
      b.label = d.values[k];
      b.low = b.high = b.centre = d.numbers[k] / d.unit_scale;
      for (const TrialResult& r : results) {
        if (r.values.texts[j] != d.values[k]) continue;
        ++b.trials;
        b.successes += succeeded(r) ? 1 : 0;
      }
      close(b);
      bins.push_back(b);
    }
    return bins;
  }
  std::vector<std::size_t> order(results.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return shown(sweep, results[a], j) < shown(sweep, results[b], j);
  });
  const std::size_t n = std::max<std::size_t>(1, std::min(max_bins, results.size() / 10));
  for (std::size_t k = 0; k < n && !order.empty(); ++k) {
    const std::size_t first = k * order.size() / n, last = (k + 1) * order.size() / n;
    if (first == last) continue;
    SuccessBin b;
    std::vector<double> values;
    for (std::size_t i = first; i < last; ++i) {
      const TrialResult& r = results[order[i]];
      values.push_back(shown(sweep, r, j));
      ++b.trials;
      b.successes += succeeded(r) ? 1 : 0;
    }
    b.low = values.front();
    b.high = values.back();
    b.centre = quantile(values, 0.5);
    b.label = fmt::format("{:.3g}..{:.3g}", b.low, b.high);
    close(b);
    bins.push_back(b);
  }
  return bins;
}

SweepTally tally(const std::vector<TrialResult>& results) {
  SweepTally t;
  t.trials = results.size();
  for (const TrialResult& r : results) {
    const bool ok = succeeded(r);
    t.successes += ok ? 1 : 0;
    t.errors += r.error.empty() ? 0 : 1;
    ++t.outcomes[static_cast<int>(goal_outcome(r))];
    if (ok && r.summary.goal_time_s) t.goal_times.push_back(*r.summary.goal_time_s);
    if (r.error.empty()) t.peak_forces.push_back(r.summary.peak_force_n);
  }
  return t;
}

report::TransitionCounts transition_counts(const std::vector<TrialResult>& results) {
  report::TransitionCounts c;
  c.trials = results.size();
  for (const TrialResult& r : results) {
    std::set<std::tuple<std::string, std::string, std::string>> taken;
    for (const RunSummary::Transition& t : r.summary.transitions) taken.insert({t.from, t.to, t.event});
    for (const auto& key : taken) ++c.taken[key];
  }
  return c;
}

std::string trial_rerun_command(const SweepDefinition& sweep, const TrialValues& values,
                                const std::string& world_path) {
  return rerun_command(
      {sweep.skill, world_path, values.seed, override_texts(sweep, values), sweep.max_time});
}

std::string results_csv(const SweepDefinition& sweep, const std::vector<TrialResult>& results,
                        const std::string& world_path) {
  const std::string& world = world_path.empty() ? sweep.world : world_path;
  std::string out;
  for (const std::string& name : results_columns(sweep))
    out += (out.empty() ? "" : ",") + csv_field(name);
  out += "\n";
  for (const TrialResult& r : results) {
    out += fmt::format("{},{}", r.values.index, r.values.seed);
    for (std::size_t j = 0; j < sweep.parameters.size(); ++j) {
      const double x = r.values.numbers[j];
      out += "," + (std::isfinite(x) ? csv_number(x) : csv_field(r.values.texts[j]));
    }
    const RunSummary& s = r.summary;
    // The state the run left for its final state (where a timeout or a fault happened).
    const std::string from = s.transitions.empty() ? "" : s.transitions.back().from;
    // kOutcomeColumns' order (results_columns.h).
    out += fmt::format(",{},{},{},{},{},{},{},{},{},{},{},{}\n", r.error.empty() ? s.result : "error",
                       csv_field(s.final_state), csv_field(from), csv_field(s.reason),
                       outcome_name(goal_outcome(r)),
                       s.seated ? (*s.seated ? "1" : "0") : "",
                       s.insertion_depth_m ? csv_number(*s.insertion_depth_m) : "",
                       s.goal_time_s ? csv_number(*s.goal_time_s) : "", csv_number(s.sim_time_s),
                       csv_number(s.peak_force_n), csv_field(r.error),
                       csv_field(trial_rerun_command(sweep, r.values, world)));
  }
  return out;
}

std::string summary_json(const SweepDefinition& sweep, const std::vector<TrialResult>& results,
                         const SweepTiming& timing, const std::string& ursim_robot) {
  const SweepTally t = tally(results);
  std::map<std::string, std::size_t> final_states;
  for (const TrialResult& r : results)
    ++final_states[r.error.empty() ? r.summary.final_state : "error"];
  const std::size_t n = results.size();
  json::Json j;
  j["sweep"] = sweep.name;
  j["file"] = sweep.file;
  j["skill"] = sweep.skill;
  j["world"] = sweep.world.empty() ? json::Json() : json::Json(sweep.world);
  j["seed"] = sweep.seed;
  j["max_time_s"] = number(sweep.max_time);
  j["trials"] = n;
  j["successes"] = t.successes;
  j["success_rate"] = number(ratio(t.successes, n));
  j["success_rate_wilson95"] = interval_json(wilson_interval(t.successes, n));
  j["goal_detection"] = {{"true_positives", t.count(GoalOutcome::kTruePositive)},
                         {"false_positives", t.count(GoalOutcome::kFalsePositive)},
                         {"true_negatives", t.count(GoalOutcome::kTrueNegative)},
                         {"false_negatives", t.count(GoalOutcome::kFalseNegative)}};
  json::Json& states = j["final_states"] = json::Json::object();
  for (const auto& [state, count] : final_states) states[state] = count;
  j["errors"] = t.errors;
  j["insertion_time_s"] = stats_json(t.goal_times);
  j["peak_force_n"] = stats_json(t.peak_forces);
  j["ursim_robot"] = ursim_robot.empty() ? json::Json() : json::Json(ursim_robot);
  j["jobs"] = timing.jobs;
  j["wall_time_s"] = number(timing.wall_time_s);
  j["trials_per_minute"] =
      number(timing.wall_time_s > 0 ? 60.0 * static_cast<double>(n) / timing.wall_time_s : NAN);
  json::Json& parameters = j["parameters"] = json::Json::array();
  for (std::size_t k = 0; k < sweep.parameters.size(); ++k) {
    const SweptParameter& p = sweep.parameters[k];
    const Distribution& d = p.distribution;
    json::Json q;
    q["name"] = p.name;
    q["distribution"] = std::string(distribution_name(d.kind));
    q["unit"] = d.unit;
    if (d.kind == DistributionKind::kUniform) {
      q["low"] = number(d.low);
      q["high"] = number(d.high);
    }
    if (d.kind == DistributionKind::kNormal) {
      q["mean"] = number(d.mean);
      q["std"] = number(d.std);
    }
    if (d.kind == DistributionKind::kFixed || d.kind == DistributionKind::kGrid)
      q["values"] = d.values;
    if (d.kind != DistributionKind::kFixed) {
      json::Json& success = q["success"] = json::Json::array();
      for (const SuccessBin& b : success_by_parameter(sweep, results, k)) {
        success.push_back({{"label", b.label},
                           {"low", number(b.low)},
                           {"high", number(b.high)},
                           {"trials", b.trials},
                           {"successes", b.successes},
                           {"rate", number(ratio(b.successes, b.trials))},
                           {"wilson95", interval_json(b.wilson)}});
      }
    }
    parameters.push_back(std::move(q));
  }
  // What the outcome depends on most (sweep_sensitivity.h), after every key above.
  const SweepSensitivity sensitivity = sweep_sensitivity(sweep, results);
  j["sensitivity_measure"] = sensitivity_measure(sensitivity);
  j["sensitivity"] = sensitivity_json(sensitivity);
  // What the false goals depend on (null without one).
  j["false_goal_sensitivity"] = t.count(GoalOutcome::kFalsePositive) > 0
                                    ? sensitivity_json(false_goal_sensitivity(sweep, results))
                                    : json::Json();
  return json::text(j);
}

std::vector<std::string> write_success_plots(const SweepDefinition& sweep,
                                             const std::vector<TrialResult>& results,
                                             const std::string& out_dir, const std::string& program) {
  std::vector<std::string> written;
  const fs::path out(out_dir);
  fs::create_directories(out);
  std::optional<report::gnuplot::Terminal> terminal;
  for (std::size_t k = 0; k < sweep.parameters.size(); ++k) {
    const SweptParameter& p = sweep.parameters[k];
    const Distribution& d = p.distribution;
    if (d.kind == DistributionKind::kFixed) continue;
    if (!terminal) terminal = report::gnuplot::find_terminal(program);
    const auto bins = success_by_parameter(sweep, results, k);
    bool numeric = true;
    for (const SuccessBin& b : bins) numeric = numeric && std::isfinite(b.centre);
    const std::string stem = "success_vs_" + p.name;
    std::string data = "# centre rate_% wilson_low_% wilson_high_% trials label\n";
    for (const SuccessBin& b : bins) {
      const double rate = b.trials ? 100.0 * static_cast<double>(b.successes) / static_cast<double>(b.trials) : NAN;
      data += fmt::format("{:.9g} {:.6g} {:.6g} {:.6g} {} \"{}/{}\"\n", b.centre, rate,
                          100.0 * b.wilson.low, 100.0 * b.wilson.high, b.trials, b.successes,
                          b.trials);
    }
    std::ofstream(out / (stem + ".dat")) << data;
    const std::string unit = d.unit.empty() ? "SI" : d.unit;
    std::string script = fmt::format("set terminal {} size 900,540 {}\n", terminal->name,
                                     terminal->name == "pngcairo" ? "font 'Sans,11'" : "");
    script += "set termoption noenhanced\n";
    script += fmt::format("set output {}\n", report::gnuplot::quoted(stem + ".png"));
    script += fmt::format("set title {}\n",
                          report::gnuplot::quoted(fmt::format(
                              "{}: success rate against {} ({} trials, 95 % Wilson intervals)",
                              sweep.name, p.name, results.size())));
    script += fmt::format(
        "set xlabel {}\nset ylabel 'success rate (%)'\nset yrange [0:110]\n",
        report::gnuplot::quoted(numeric ? fmt::format("{} ({})", p.name, unit) : p.name));
    script += "set grid\nset key bottom right\nset offsets graph 0.05, graph 0.05, 0, 0\n";
    const std::string x = numeric ? "1" : "0";
    script += fmt::format(
        "plot {f} using {x}:2:3:4{tics} with yerrorbars pt 7 ps 1.2 lc rgb '#1f77b4' title "
        "'success rate (label: successes/trials)', \\\n     {f} using {x}:2 with lines lc rgb "
        "'#1f77b4' notitle, \\\n"
        "     {f} using {x}:(103):6 with labels font ',9' tc rgb '#505050' notitle\n",
        fmt::arg("f", report::gnuplot::quoted(stem + ".dat")), fmt::arg("x", x),
        fmt::arg("tics", numeric ? "" : ":xticlabels(7)"));
    if (!numeric) {  // the label column of a categorical grid: the value as written
      data.clear();
      data = "# index rate_% wilson_low_% wilson_high_% trials successes/trials value\n";
      for (const SuccessBin& b : bins) {
        const double rate = b.trials ? 100.0 * static_cast<double>(b.successes) / static_cast<double>(b.trials) : NAN;
        data += fmt::format("0 {:.6g} {:.6g} {:.6g} {} \"{}/{}\" \"{}\"\n", rate, 100.0 * b.wilson.low,
                            100.0 * b.wilson.high, b.trials, b.successes, b.trials, b.label);
      }
      std::ofstream(out / (stem + ".dat")) << data;
    }
    std::ofstream(out / (stem + ".gp")) << script;
    report::gnuplot::draw(program, out, stem + ".gp", out / (stem + ".png"));
    written.push_back((out / (stem + ".png")).string());
  }
  return written;
}

}  // namespace smp::montecarlo
