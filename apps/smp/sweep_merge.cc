#include "sweep_merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <stdexcept>

#include "cli_support.h"
#include "file_digest.h"
#include "smp/montecarlo/results_rows.h"
#include "smp/montecarlo/results_table.h"
#include "smp/montecarlo/statistics.h"
#include "smp/montecarlo/sweep_report.h"
#include "smp/montecarlo/trial_runner.h"
#include "sweep_shard.h"

namespace smp::cli {
namespace {

namespace fs = std::filesystem;
using montecarlo::TrialResult;
constexpr const char* kCommand = "sweep merge";

// A refusal: main's guard prints it as "smp sweep merge: error: ..." and exits 2.
[[noreturn]] void refuse(const std::string& message) { throw std::runtime_error(message); }

std::string text_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Shard {
  std::string dir;  // as given
  ShardManifest manifest;
};

Shard read_shard(const std::string& dir) {
  if (!fs::is_directory(dir))
    refuse(fmt::format("no folder {}: name a shard's output folder", dir));
  const fs::path manifest = fs::path(dir) / "shard.json";
  if (!fs::is_regular_file(manifest))
    refuse(fmt::format("{} has no shard.json: not the output of smp sweep --shard", dir));
  json::Json j;
  try {
    j = json::Json::parse(text_of(manifest));
  } catch (const json::Json::parse_error& e) {
    refuse(fmt::format("{}: not JSON: {}", manifest.string(), e.what()));
  }
  return {dir, manifest_of(j, manifest.string())};
}

// The shards must have run the same sweep with the same smp: the first that differs, named.
void check_same(const Shard& a, const Shard& b) {
  const ShardManifest &x = a.manifest, &y = b.manifest;
  const auto differ = [&](const char* what, const std::string& u, const std::string& v) {
    refuse(fmt::format("shards of different {}: {} has {}, {} has {}", what, a.dir, u, b.dir, v));
  };
  if (x.build != y.build) differ("builds", "smp " + x.build, "smp " + y.build);
  if (x.seed != y.seed)
    differ("seeds", fmt::format("seed {}", x.seed), fmt::format("seed {}", y.seed));
  if (x.trials != y.trials)
    differ("trial counts", fmt::format("{} trials per grid point", x.trials),
           fmt::format("{} trials per grid point", y.trials));
  if (x.file_sha256 != y.file_sha256)
    differ("sweep files", fmt::format("{} (sha256 {})", x.file, x.file_sha256.substr(0, 12)),
           fmt::format("{} (sha256 {})", y.file, y.file_sha256.substr(0, 12)));
  if (x.skill_sha256 != y.skill_sha256)
    differ("skill files", fmt::format("{} (sha256 {})", x.skill, x.skill_sha256.substr(0, 12)),
           fmt::format("{} (sha256 {})", y.skill, y.skill_sha256.substr(0, 12)));
  if (x.world_sha256 != y.world_sha256)
    differ("world files", fmt::format("{} (sha256 {})", x.world, x.world_sha256.substr(0, 12)),
           fmt::format("{} (sha256 {})", y.world, y.world_sha256.substr(0, 12)));
  if (x.shard.count != y.shard.count)
    differ("splits (overlapping shards)", "shard " + shard_name(x.shard),
           "shard " + shard_name(y.shard));
}

// Each of the N shards exactly once, each complete: else the shards named.
void check_cover(const std::vector<Shard>& shards) {
  const std::size_t n = shards.front().manifest.shard.count;
  const std::size_t total = shards.front().manifest.total_trials;
  std::map<std::size_t, const Shard*> by_index;
  for (const Shard& s : shards) {
    const auto [at, fresh] = by_index.emplace(s.manifest.shard.index, &s);
    if (!fresh)
      refuse(fmt::format("shard {} given twice (overlapping shards): {} and {}",
                         shard_name(s.manifest.shard), at->second->dir, s.dir));
  }
  std::string missing;
  std::size_t missed = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (by_index.count(k)) continue;
    const montecarlo::TrialShard shard{k, n};
    missing += fmt::format("{}{} (trials {})", missed++ ? ", " : "", shard_name(shard),
                           shard_trials_text(shard, total));
  }
  if (missed)
    refuse(fmt::format("missing shard{} {}: give every shard's output folder",
                       missed == 1 ? "" : "s", missing));
  for (const Shard& s : shards) {
    const std::size_t share = s.manifest.shard.trials(total);
    if (s.manifest.trials_run != share)
      refuse(fmt::format("{}: shard {} ran {} of its {} trials (interrupted): run it again", s.dir,
                         shard_name(s.manifest.shard), s.manifest.trials_run, share));
  }
}

// The sweep as the shards ran it, from the text they recorded.
montecarlo::SweepDefinition sweep_of(const Shard& first) {
  const ShardManifest& m = first.manifest;
  if (sha256_hex(m.sweep_text) != m.file_sha256)
    refuse(fmt::format("{}/shard.json: its sweep_text is not the file whose sha256 it records",
                       first.dir));
  montecarlo::SweepLoad loaded = montecarlo::load_sweep_text(m.sweep_text, m.file);
  if (!loaded.sweep)
    refuse(fmt::format("{}/shard.json: its sweep file does not load: {}", first.dir,
                       loaded.diagnostics.text()));
  montecarlo::SweepDefinition s = *loaded.sweep;
  s.trials = m.trials;
  if (s.total_trials() != m.total_trials)
    refuse(fmt::format("{}/shard.json: {} trials, the sweep file makes {}", first.dir,
                       m.total_trials, s.total_trials()));
  return s;
}

struct ShardRows {
  montecarlo::ResultsTable table;
  std::vector<TrialResult> results;
};

// A shard's results.csv: exactly its trials, in order, each a row of this sweep, and the file
// exactly what its rows write again (so the merged file is the unsharded one's bytes).
ShardRows rows_of(const montecarlo::SweepDefinition& s, const Shard& shard) {
  const fs::path csv = fs::path(shard.dir) / "results.csv";
  if (!fs::is_regular_file(csv)) refuse(fmt::format("{} has no results.csv", shard.dir));
  const std::string text = text_of(csv);
  ShardRows r;
  r.table = montecarlo::parse_results_csv(text, csv.string());
  r.results = montecarlo::trial_results_of(s, r.table, csv.string());
  const montecarlo::TrialShard& k = shard.manifest.shard;
  const std::size_t share = k.trials(s.total_trials());
  bool theirs = r.results.size() == share;
  for (std::size_t i = 0; theirs && i < share; ++i)
    theirs = r.results[i].values.index == k.trial(i);
  if (!theirs)
    refuse(fmt::format("{} holds trials {}, shard {} is trials {}", csv.string(),
                       r.table.trial_ranges(), shard_name(k),
                       shard_trials_text(k, s.total_trials())));
  std::string again = montecarlo::csv_line(r.table.columns);
  for (const auto& row : r.table.rows) again += montecarlo::csv_line(row);
  if (again != text)
    refuse(fmt::format("{}: its rows do not write back to the same bytes (edited by hand?)",
                       csv.string()));
  return r;
}

}  // namespace

CLI::App* add_sweep_merge(CLI::App& sweep, SweepMergeArgs& a) {
  CLI::App* c = sweep.add_subcommand(
      "merge", "combine the output folders of smp sweep --shard K/N into the unsharded sweep's");
  c->add_option("out", a.out, "the merged output folder")->required();
  c->add_option("shards", a.shards, "every shard's output folder (holding shard.json)")->required();
  c->add_flag("!--no-figures", a.figures, "skip the PNG plots");
  c->add_flag("--quiet", a.quiet, "no summary line");
  return c;
}

int sweep_merge(const SweepMergeArgs& a) {
  std::vector<Shard> shards;
  for (const std::string& dir : a.shards) shards.push_back(read_shard(dir));
  std::error_code ec;
  for (const Shard& s : shards)
    if (fs::exists(a.out) && fs::equivalent(a.out, s.dir, ec))
      refuse(fmt::format("{} is the shard {}'s folder: merge into another", a.out, s.dir));
  for (const Shard& s : shards) check_same(shards.front(), s);
  check_cover(shards);
  const montecarlo::SweepDefinition s = sweep_of(shards.front());

  // The rows by trial: shard K's k-th row is trial K - 1 + k N.
  std::vector<ShardRows> rows;
  for (const Shard& shard : shards) rows.push_back(rows_of(s, shard));
  const std::size_t total = s.total_trials();
  std::vector<TrialResult> results(total);
  std::vector<const std::vector<std::string>*> cells(total);
  montecarlo::SweepTiming timing{0.0, 0};
  TransitionCounts counts;
  for (std::size_t k = 0; k < shards.size(); ++k) {
    for (std::size_t i = 0; i < rows[k].results.size(); ++i) {
      const std::size_t trial = rows[k].results[i].values.index;
      results[trial] = std::move(rows[k].results[i]);
      cells[trial] = &rows[k].table.rows[i];
    }
    const ShardManifest& m = shards[k].manifest;
    timing.jobs += m.jobs;  // the shards ran at once: their threads added, the longest's time
    timing.wall_time_s = std::max(timing.wall_time_s, m.wall_time_s);
    for (const auto& [key, n] : m.transitions.taken) counts.taken[key] += n;
  }
  counts.trials = total;

  fs::create_directories(a.out);
  const fs::path out(a.out);
  std::string csv = montecarlo::csv_line(rows.front().table.columns);
  for (const auto* row : cells) csv += montecarlo::csv_line(*row);
  write_file((out / "results.csv").string(), csv);
  write_file((out / "summary.json").string(), montecarlo::summary_json(s, results, timing));
  // states.dot needs the skill's machine: loaded as the sweep loads it, as trial 0.
  const montecarlo::TrialLoad first = montecarlo::load_trial(s, 0);
  if (first.trial) {
    const std::string dot = skill_dot(first.trial->skill, &counts);
    write_file((out / "states.dot").string(), dot);
    if (a.figures) {
      try {
        render_dot(dot, out / "states.png", "png");
      } catch (const GraphvizError& e) {
        print_warning(kCommand, fmt::format("no state graph: {}", e.what()));
      }
    }
  } else {
    print_warning(kCommand, fmt::format("no states.dot: the skill did not load: {}",
                                        first.error ? first.error->text() : "?"));
  }
  if (a.figures) {
    try {
      montecarlo::write_success_plots(s, results, a.out);
    } catch (const std::exception& e) {
      print_warning(kCommand, fmt::format("no plots: {}", e.what()));
    }
  }

  const montecarlo::SweepTally t = montecarlo::tally(results);
  if (!a.quiet) {
    const montecarlo::Interval ci = montecarlo::wilson_interval(t.successes, total);
    fmt::print(
        "sweep {}: {} shards merged into {}: {}/{} succeeded ({:.1f} %, 95 % interval "
        "{:.1f}-{:.1f} %), {} false goals{}\n",
        s.name, shards.size(), a.out, t.successes, total,
        100.0 * static_cast<double>(t.successes) / static_cast<double>(total), 100.0 * ci.low,
        100.0 * ci.high, t.count(GoalOutcome::kFalsePositive),
        t.errors ? fmt::format("; {} trials could not run (see results.csv)", t.errors) : "");
  }
  return t.errors ? kExitFailure : kExitSuccess;
}

}  // namespace smp::cli
