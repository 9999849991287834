#include "smp/montecarlo/tune_outputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "smp/config/yaml_text.h"
#include "smp/files/read_file.h"
#include "smp/report/gnuplot.h"
#include "smp/trace/json.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;
using json::number;

// The skill's or world's text as its loader reads it (the one bounded reader, the loaders'
// bound); "" when it cannot be read (then the loader has said why).
std::string file_text(const std::string& path) {
  try {
    return files::read_regular_file(path, config::kMaxFileBytes, "a skill or world file");
  } catch (const files::ReadError&) {
    return "";
  }
}

// FNV-1a, 64 bits: a fingerprint of a file's bytes (not a security hash).
std::string fingerprint(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return fmt::format("{:016x}", h);
}

std::string csv_header(const TuneDefinition& tune) {
  std::string h = "generation,index";
  for (const SearchedParameter& p : tune.search)
    h += fmt::format(",{} ({})", p.name, p.unit.empty() ? "SI" : p.unit);
  return h +
         ",trials,successes,false_goals,errors,median_time_s,p95_time_s,peak_force_n,"
         "objective_s,feasible,fitness,key";
}

constexpr std::size_t kMeasures = 9;  // CandidateScore::measures()

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

json::Json score_json(const CandidateScore& c) {
  return {{"trials", c.trials},
          {"successes", c.successes},
          {"success_rate", number(c.success_rate())},
          {"false_goals", c.false_goals},
          {"errors", c.errors},
          {"median_time_s", number(c.median_time)},
          {"p95_time_s", number(c.p95_time)},
          {"peak_force_n", number(c.peak_force)},
          {"objective_s", number(c.objective)},
          {"feasible", c.feasible}};
}

}  // namespace

std::string tune_csv(const TuneDefinition& tune, const std::vector<EvaluationRecord>& records) {
  std::string out = csv_header(tune) + "\n";
  for (const EvaluationRecord& r : records) {
    out += fmt::format("{},{}", r.generation, r.index);
    const std::vector<double> si = si_values(tune, r.x);
    for (std::size_t j = 0; j < si.size(); ++j)
      out += fmt::format(",{:.9g}", si[j] / tune.search[j].unit_scale);
    for (const double m : r.result.measures) out += fmt::format(",{:.17g}", m);
    out += fmt::format(",{:.17g},{}\n", r.result.fitness, vector_key(r.x));
  }
  return out;
}

std::optional<EvaluationCache> read_tune_csv(const TuneDefinition& tune, const std::string& text,
                                             std::string* error) {
  std::istringstream in(text);
  std::string line;
  const auto fail = [&](const std::string& why) -> std::optional<EvaluationCache> {
    if (error != nullptr) *error = why;
    return std::nullopt;
  };
  if (!std::getline(in, line) || line != csv_header(tune))
    return fail("its header is not this tune's (another search, or not a tune.csv)");
  EvaluationCache cache;
  const std::size_t columns = 2 + tune.search.size() + kMeasures + 2;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != columns)
      return fail(fmt::format("line {} has {} cells, the header {}", row, cells.size(), columns));
    Evaluation e;
    const std::size_t first = 2 + tune.search.size();
    for (std::size_t k = first; k < first + kMeasures + 1; ++k) {
      char* end = nullptr;
      const double v = std::strtod(cells[k].c_str(), &end);
      if (cells[k].empty() || *end != '\0')
        return fail(fmt::format("line {}: '{}' is not a number", row, cells[k]));
      if (k < first + kMeasures)
        e.measures.push_back(v);
      else
        e.fitness = v;
    }
    cache[cells.back()] = std::move(e);
  }
  return cache;
}

std::string search_signature(const TuneDefinition& t) {
  // The files by their contents, not their paths: a run resumed from another folder is the same.
  std::string s = fmt::format("skill {}; world {}; search", fingerprint(file_text(t.skill)),
                              t.world.empty() ? "-" : fingerprint(file_text(t.world)));
  for (const SearchedParameter& p : t.search)
    s += fmt::format(" {} {:a} {:a} {}", p.name, p.low, p.high,
                     p.scale == SearchScale::kLog ? "log" : "linear");
  s +=
      fmt::format("; training {} {} {:a}", t.training.trials, t.training.seed, t.training.max_time);
  for (const SweptParameter& p : t.training.parameters) {
    const Distribution& d = p.distribution;
    s += fmt::format(" {} {}", p.name, distribution_name(d.kind));
    for (const std::string& v : d.values) s += " " + v;
    s += fmt::format(" {:a} {:a} {:a} {:a}", d.low, d.high, d.mean, d.std);
  }
  s += fmt::format("; objective {} {:a}; constraint {:a} {}; optimizer {} {} {} {:a}",
                   time_statistic_name(t.objective.time), t.objective.peak_force_weight,
                   t.constraint.success, t.constraint.false_goals, t.optimizer.algorithm,
                   t.optimizer.population, t.optimizer.seed, t.optimizer.step);
  return s;
}

std::string checkpoint_json(const TuneDefinition& tune, const CheckpointState& state) {
  const json::Json j = {{"tune", tune.name},
                        {"file", tune.file},
                        {"generation", state.generation},
                        {"evaluations", state.evaluations},
                        {"resume", state.resume_command},
                        {"signature", search_signature(tune)},
                        {"tune_csv", state.tune_csv}};
  return json::text(j);
}

std::optional<std::string> checkpoint_tune_csv(const std::string& json_text) {
  const json::Json j = json::Json::parse(json_text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("tune_csv") || !j["tune_csv"].is_string())
    return std::nullopt;
  return j["tune_csv"].get<std::string>();
}

std::string tune_csv_fingerprint(const std::string& text) { return fingerprint(text); }

std::optional<std::string> checkpoint_signature(const std::string& json_text) {
  const json::Json j = json::Json::parse(json_text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("signature") || !j["signature"].is_string())
    return std::nullopt;
  return j["signature"].get<std::string>();
}

WrittenValues written_values(const TuneDefinition& tune, const std::vector<double>& si) {
  WrittenValues w;
  for (std::size_t j = 0; j < tune.search.size(); ++j) {
    const SearchedParameter& p = tune.search[j];
    std::string text;
    double value = si[j];
    // 4 significant digits, more when the rounding would leave the range.
    for (int digits = 4; digits <= 17; ++digits) {
      text = fmt::format("{:.{}g}{}{}", si[j] / p.unit_scale, digits, p.unit.empty() ? "" : " ",
                         p.unit);
      const auto n = written_number(text);
      value = n ? n->si : si[j];
      if (value >= p.low && value <= p.high) break;
    }
    w.texts.push_back(text);
    w.si.push_back(value);
  }
  return w;
}

std::string best_skill_text(const TuneDefinition& tune, const std::string& skill_text,
                            const std::vector<std::string>& texts) {
  std::vector<std::size_t> order(tune.search.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return tune.search[a].current_offset > tune.search[b].current_offset;
  });
  std::string out = skill_text;
  for (const std::size_t j : order) {  // from the end, so that earlier offsets stay valid
    const SearchedParameter& p = tune.search[j];
    if (p.current_offset > out.size() ||
        out.compare(p.current_offset, p.current_text.size(), p.current_text) != 0)
      throw std::runtime_error(fmt::format("{}: '{}' is no longer at {}:{}: the file changed",
                                           tune.skill, p.current_text, p.current_at.line,
                                           p.current_at.column));
    out.replace(p.current_offset, p.current_text.size(), texts[j]);
  }
  return out;
}

std::string tune_summary_json(const TuneDefinition& tune,
                              const std::vector<EvaluationRecord>& records, const TuneSummary& s) {
  json::Json j = {
      {"tune", tune.name},
      {"file", tune.file},
      {"skill", tune.skill},
      {"world", tune.world},
      {"objective", fmt::format("{} of time + {} s/N x peak force (a failed trial's "
                                "time: max_time, {} s)",
                                time_statistic_name(tune.objective.time),
                                tune.objective.peak_force_weight, tune.training.max_time)},
      {"constraint",
       {{"success", tune.constraint.success}, {"false_goals", tune.constraint.false_goals}}},
      {"training",
       {{"trials", tune.training.total_trials()},
        {"seeds", json::Json::array({tune.training.seed,
                                     tune.training.seed + tune.training.total_trials() - 1})}}},
      {"evaluations", s.evaluations},
      {"generations", s.generations},
      {"end", s.end},
      {"wall_time_s", number(s.wall_time_s)},
      {"jobs", s.jobs}};
  if (s.best) {
    const EvaluationRecord& r = records.at(*s.best);
    const CandidateScore c = CandidateScore::from(r.result.measures, r.result.fitness);
    json::Json values = json::Json::object();
    for (std::size_t k = 0; k < tune.search.size(); ++k)
      values[tune.search[k].name] = s.best_values.texts.at(k);
    j["best"] = {{"generation", r.generation},
                 {"index", r.index},
                 {"values", values},
                 {"fitness", number(r.result.fitness)},
                 {"training", score_json(c)}};
  } else {
    j["best"] = nullptr;
  }
  if (s.held_out) {
    json::Json h = score_json(s.held_out->score);
    const std::uint64_t n = tune.held_out().total_trials();
    h["seeds"] = json::Json::array({tune.held_out_seed, tune.held_out_seed + n - 1});
    h["wilson_95"] =
        json::Json::array({number(s.held_out->wilson.low), number(s.held_out->wilson.high)});
    j["held_out"] = h;
  } else {
    j["held_out"] = nullptr;
  }
  return json::text(j);
}

std::string write_convergence_plot(const TuneDefinition& tune,
                                   const std::vector<EvaluationRecord>& records,
                                   const std::string& out_dir, const std::string& program) {
  const fs::path out(out_dir);
  const report::gnuplot::Terminal terminal = report::gnuplot::find_terminal(program);
  std::string data =
      "# evaluation best_fitness_s best_feasible_objective_s objective_s_if_feasible\n";
  double best = INFINITY, feasible = INFINITY;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const EvaluationRecord& r = records[i];
    best = std::min(best, r.result.fitness);
    const CandidateScore c = CandidateScore::from(r.result.measures, r.result.fitness);
    if (c.feasible) feasible = std::min(feasible, c.objective);
    data += fmt::format("{} {:.9g} {} {}\n", i + 1, best,
                        std::isfinite(feasible) ? fmt::format("{:.9g}", feasible) : "NaN",
                        c.feasible ? fmt::format("{:.9g}", c.objective) : "NaN");
  }
  std::ofstream(out / "convergence.dat") << data;
  std::string script = fmt::format("set terminal {} size 900,540 {}\n", terminal.name,
                                   terminal.name == "pngcairo" ? "font 'Sans,11'" : "");
  script += "set termoption noenhanced\nset output 'convergence.png'\n";
  script += fmt::format("set title {}\n",
                        report::gnuplot::quoted(fmt::format(
                            "{}: best so far against evaluation ({} training trials each)",
                            tune.name, tune.training.total_trials())));
  script += "set xlabel 'evaluation'\nset ylabel 's'\nset grid\nset key top right\n";
  script += fmt::format(
      "plot 'convergence.dat' using 1:2 with steps lw 4 lc rgb '#1f77b4' title 'best fitness "
      "(a penalty while infeasible)', \\\n     'convergence.dat' using 1:3 with "
      "steps lw 2 dt 2 lc rgb '#2ca02c' title 'best feasible objective ({} time)', \\\n"
      "     'convergence.dat' using 1:4 with points pt 7 ps 0.8 lc rgb '#505050' title 'each "
      "feasible candidate'\n",
      time_statistic_name(tune.objective.time));
  std::ofstream(out / "convergence.gp") << script;
  report::gnuplot::draw(program, out, "convergence.gp", out / "convergence.png");
  return (out / "convergence.png").string();
}

}  // namespace smp::montecarlo
