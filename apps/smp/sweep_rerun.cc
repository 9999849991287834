#include "sweep_rerun.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <filesystem>

#include "cli_support.h"
#include "run.h"
#include "smp/files/read_file.h"
#include "smp/montecarlo/results_table.h"
#include "smp/montecarlo/sweep_file.h"
#include "smp/trace/json.h"
#include "smp/trace/trace_header.h"

namespace smp::cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kCommand = "sweep rerun";

constexpr std::uintmax_t kMaxSummaryBytes = 16 << 20;  // a summary.json: a few kB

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

// TRIAL as given: digits only ("", "-1", "+3", "0x10", " 2" are not trials).
std::optional<std::size_t> trial_index(const std::string& text) {
  std::size_t n = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, n);
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || error != std::errc() ||
      at != end)
    return std::nullopt;
  return n;
}

// The SI number of a --set's value as the loaders read it ("6 mm/s": 0.006), else nothing.
std::optional<double> si_of(const std::string& value) {
  const auto n = montecarlo::written_number(value);
  return n ? std::optional<double>(n->si) : std::nullopt;
}

// How the rerun command differs from what the row and the sweep ran ("" when it does not): its
// seed, each drawn value (results.csv's columns between seed and result), no --set beyond
// them, and the sweep's time limit, skill and world (summary.json, when the folder has one).
std::string command_mismatch(const montecarlo::ResultsTable& table,
                             const std::vector<std::string>& cells, const RunArgs& r,
                             const std::optional<json::Json>& sweep_summary) {
  const auto cell = [&](const std::string& column) {
    return cells[static_cast<std::size_t>(table.index(column))];
  };
  if (table.index("seed") >= 0 && fmt::format("{}", r.seed) != cell("seed"))
    return fmt::format("--seed {}, the row's seed is {}", r.seed, cell("seed"));
  const int first = table.index("seed") + 1, last = table.index("result");
  std::size_t matched = 0;
  for (int c = first; c < last && first > 0; ++c) {
    const std::string& name = table.columns[static_cast<std::size_t>(c)];
    const std::string& drawn = cells[static_cast<std::size_t>(c)];
    const auto set = std::find_if(r.sets.begin(), r.sets.end(), [&](const std::string& s) {
      return s.rfind(name + "=", 0) == 0;
    });
    if (set == r.sets.end()) return fmt::format("no --set {}=..., the row drew {}", name, drawn);
    const std::string value = set->substr(name.size() + 1);
    const auto si = si_of(value), row = si_of(drawn);
    if (!(value == drawn || (si && row && *si == *row)))
      return fmt::format("--set {}={}, the row drew {}", name, value, drawn);
    ++matched;
  }
  if (matched != r.sets.size())
    return fmt::format("{} --set, the row drew {} values", r.sets.size(), matched);
  if (sweep_summary) {
    const json::Json& s = *sweep_summary;
    if (s.contains("max_time_s") && s["max_time_s"].is_number() &&
        s["max_time_s"].get<double>() != r.max_time)
      return fmt::format("--max-time {}, the sweep's is {} s", r.max_time,
                         s["max_time_s"].get<double>());
    if (summary_text(s, "skill") != "" && summary_text(s, "skill") != r.skill)
      return fmt::format("the skill {}, the sweep's is {}", r.skill, summary_text(s, "skill"));
    if (summary_text(s, "world") != "" && summary_text(s, "world") != r.world)
      return fmt::format("--world {}, the sweep's is {}", r.world, summary_text(s, "world"));
  }
  return "";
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
  const montecarlo::ResultsTable table = montecarlo::read_results_csv(csv.string());
  const int rerun = table.index("rerun");
  if (rerun < 0) {
    print_error(kCommand, fmt::format("{} has no rerun column: written by an older smp sweep, run "
                                      "the sweep again",
                                      csv.string()));
    return kExitBadInput;
  }
  const std::optional<std::size_t> trial = trial_index(a.trial);
  if (!trial) {
    print_error(kCommand, fmt::format("trial '{}' is not a whole number 0 or more (the trials of "
                                      "{}: {})",
                                      a.trial, csv.string(), table.trial_ranges()));
    return kExitBadInput;
  }
  const std::optional<std::size_t> row = table.find_trial(*trial);
  if (!row) {
    print_error(kCommand, fmt::format("trial {} is not in {} (trials {})", *trial, csv.string(),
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
  // It must be the command of what the row ran: an edited cell would reproduce something else.
  std::optional<json::Json> sweep_summary;
  if (fs::is_regular_file(dir / "summary.json")) {
    try {
      sweep_summary = json::Json::parse(files::read_regular_file(
          (dir / "summary.json").string(), kMaxSummaryBytes, "a sweep's summary.json"));
    } catch (const std::exception&) {  // (an unreadable summary: the row alone is checked)
    }
  }
  const std::string mismatch = command_mismatch(table, cells, r, sweep_summary);
  if (!mismatch.empty()) {
    print_error(kCommand,
                fmt::format("{}: the rerun command is not the trial's: {}", at, mismatch));
    return kExitBadInput;
  }
  r.out = a.out.empty() ? (dir / "trials" / fmt::format("{:03}", *trial)).string() : a.out;
  r.quiet = a.quiet;
  r.video = a.video;
  if (!a.quiet) fmt::print("trial {}: {}\n", *trial, command);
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
                                        *trial, cell("error")));
    return rc;
  }
  if (!fs::exists(summary_path)) {
    print_error(kCommand,
                fmt::format("the rerun wrote no {} (exit {})", summary_path.string(), rc));
    return rc == 0 ? kExitFailure : rc;
  }
  const json::Json s = json::Json::parse(
      files::read_regular_file(summary_path.string(), kMaxSummaryBytes, "a run's summary.json"));
  const double sim_time = s.value("sim_time_s", -1.0);
  const std::string sweep_time = cell("sim_time_s");
  const bool same = summary_text(s, "result") == cell("result") &&
                    summary_text(s, "final_state") == cell("final_state") && !sweep_time.empty() &&
                    std::strtod(sweep_time.c_str(), nullptr) == sim_time;
  if (!same) {
    print_error(kCommand,
                fmt::format("trial {} not reproduced: {} has {} in '{}' after {} s, the rerun {} "
                            "in '{}' after {} s",
                            *trial, at, cell("result"), cell("final_state"), sweep_time,
                            summary_text(s, "result"), summary_text(s, "final_state"),
                            summary_text(s, "sim_time_s")));
    return kExitFailure;
  }
  fmt::print("trial {} reproduced: {} in '{}' after {} s, as in {}\n", *trial, cell("result"),
             cell("final_state"), summary_text(s, "sim_time_s"), csv.string());
  return rc;
}

}  // namespace smp::cli
