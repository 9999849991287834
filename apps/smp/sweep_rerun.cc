#include "sweep_rerun.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.h"
#include "run.h"
#include "smp/montecarlo/results_table.h"
#include "smp/trace/json.h"
#include "smp/trace/trace_header.h"

namespace smp::cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kCommand = "sweep rerun";

std::string text_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// What a folder holds, for a message: "a, b, c" (at most `most` names, sorted), "nothing".
std::string listing(const fs::path& dir, std::size_t most = 8) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    names.push_back(e.path().filename().string() + (e.is_directory() ? "/" : ""));
  std::sort(names.begin(), names.end());
  if (names.empty()) return "nothing";
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < most; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > most) out += fmt::format(" and {} more", names.size() - most);
  return out;
}

// The sweep output folders beside a missing one (those holding a results.csv).
std::string sweeps_beside(const fs::path& missing) {
  const fs::path parent = missing.parent_path().empty() ? fs::path(".") : missing.parent_path();
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec))
    if (fs::exists(e.path() / "results.csv")) names.push_back((e.path()).string());
  std::sort(names.begin(), names.end());
  if (names.empty()) return fmt::format("{} holds no sweep output folder", parent.string());
  std::string out = "sweep output folders there: ";
  for (std::size_t i = 0; i < names.size() && i < 5; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > 5) out += fmt::format(" and {} more", names.size() - 5);
  return out;
}

// The summary's value as results.csv writes it ("" when absent).
std::string summary_text(const json::Json& s, const char* key) {
  if (!s.contains(key) || s[key].is_null()) return "";
  return s[key].is_string() ? s[key].get<std::string>() : s[key].dump();
}

}  // namespace

CLI::App* add_sweep_rerun(CLI::App& sweep, SweepRerunArgs& a) {
  CLI::App* c = sweep.add_subcommand(
      "rerun", "run one trial of a sweep again, with its trace and figures, as results.csv says");
  c->add_option("out_dir", a.sweep_out, "the sweep's output folder (holding results.csv)")
      ->required();
  c->add_option("trial", a.trial, "the trial (results.csv's trial column)")->required();
  c->add_option("--out", a.out, "output folder (default: OUT/trials/<trial>)");
  c->add_flag("--video", a.video, "also write run.mp4 (smp run --video)");
  c->add_flag("--quiet", a.quiet, "print only the result lines");
  return c;
}

int sweep_rerun(const SweepRerunArgs& a) {
  const fs::path dir(a.sweep_out);
  if (!fs::is_directory(dir)) {
    print_error(kCommand, fmt::format("no folder {} ({}): name the output folder of a smp sweep",
                                      a.sweep_out, sweeps_beside(dir)));
    return kExitBadInput;
  }
  const fs::path csv = dir / "results.csv";
  if (!fs::is_regular_file(csv)) {
    print_error(kCommand, fmt::format("{} has no results.csv, not a sweep's output folder (it "
                                      "holds {})",
                                      a.sweep_out, listing(dir)));
    return kExitBadInput;
  }
  const montecarlo::ResultsTable table = montecarlo::parse_results_csv(text_of(csv), csv.string());
  const int rerun = table.index("rerun");
  if (rerun < 0) {
    print_error(kCommand, fmt::format("{} has no rerun column: written by an older smp sweep, run "
                                      "the sweep again",
                                      csv.string()));
    return kExitBadInput;
  }
  const std::optional<std::size_t> row = table.find_trial(a.trial);
  if (!row) {
    print_error(kCommand, fmt::format("trial {} is not in {} (trials {})", a.trial, csv.string(),
                                      table.trial_ranges()));
    return kExitBadInput;
  }
  const std::vector<std::string>& cells = table.rows[*row];
  const std::string at = fmt::format("{}:{}", csv.string(), table.row_lines[*row]);
  const std::string& command = cells[static_cast<std::size_t>(rerun)];
  const auto words = shell_words(command);
  if (!words || words->size() < 3 || (*words)[0] != "smp" || (*words)[1] != "run") {
    print_error(kCommand,
                fmt::format("{}: the rerun cell is not a smp run command: {}", at, command));
    return kExitBadInput;
  }

  // The command line read by smp run's own options.
  RunArgs r;
  {
    CLI::App app;
    add_run(app, r);
    std::vector<std::string> args(words->begin() + 1, words->end());
    std::reverse(args.begin(), args.end());  // CLI11 takes them last first
    try {
      app.parse(args);
    } catch (const CLI::ParseError& e) {
      print_error(kCommand, fmt::format("{}: the rerun command: {}", at, e.what()));
      return kExitBadInput;
    }
  }
  r.out = a.out.empty() ? (dir / "trials" / fmt::format("{:03}", a.trial)).string() : a.out;
  r.quiet = a.quiet;
  r.video = a.video;
  if (!a.quiet) fmt::print("trial {}: {}\n", a.trial, command);
  std::fflush(stdout);
  const int rc = run(r);

  // The rerun must end as the trial did: deterministic runs, the same code.
  const fs::path summary_path = fs::path(r.out) / "summary.json";
  const auto cell = [&](const char* column) {
    const int i = table.index(column);
    return i < 0 ? std::string() : cells[static_cast<std::size_t>(i)];
  };
  if (cell("result") == "error") {
    print_warning(kCommand, fmt::format("trial {} could not run in the sweep ({}): nothing to "
                                        "compare",
                                        a.trial, cell("error")));
    return rc;
  }
  if (!fs::exists(summary_path)) {
    print_error(kCommand,
                fmt::format("the rerun wrote no {} (exit {})", summary_path.string(), rc));
    return rc == 0 ? kExitFailure : rc;
  }
  const json::Json s = json::Json::parse(text_of(summary_path));
  const double sim_time = s.value("sim_time_s", -1.0);
  const std::string sweep_time = cell("sim_time_s");
  const bool same = summary_text(s, "result") == cell("result") &&
                    summary_text(s, "final_state") == cell("final_state") && !sweep_time.empty() &&
                    std::strtod(sweep_time.c_str(), nullptr) == sim_time;
  if (!same) {
    print_error(kCommand,
                fmt::format("trial {} not reproduced: {} has {} in '{}' after {} s, the rerun {} "
                            "in '{}' after {} s",
                            a.trial, at, cell("result"), cell("final_state"), sweep_time,
                            summary_text(s, "result"), summary_text(s, "final_state"),
                            summary_text(s, "sim_time_s")));
    return kExitFailure;
  }
  fmt::print("trial {} reproduced: {} in '{}' after {} s, as in {}\n", a.trial, cell("result"),
             cell("final_state"), summary_text(s, "sim_time_s"), csv.string());
  return rc;
}

}  // namespace smp::cli
