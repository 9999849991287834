#include "smp/montecarlo/shard_output.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "smp/files/read_file.h"
#include "smp/montecarlo/file_digest.h"
#include "smp/montecarlo/results_rows.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse_shard(const std::string& message) { throw MergeRefused(message); }

constexpr std::uintmax_t kMaxManifestBytes = 64 << 20;  // the sweep's text and the transitions

// The file's whole text through the one bounded reader (a device, a pipe or too large a file
// is refused as the merge refuses any shard it cannot take).
std::string shard_file_text(const fs::path& path, std::uintmax_t max_bytes, std::string_view what) {
  try {
    return files::read_regular_file(path.string(), max_bytes, what);
  } catch (const files::ReadError& e) {
    refuse_shard(e.what());
  }
}

}  // namespace

ShardOutput read_shard_output(const std::string& folder) {
  if (!fs::is_directory(folder))
    refuse_shard(fmt::format("no folder {}: name a shard's output folder", folder));
  const fs::path manifest = fs::path(folder) / "shard.json";
  if (!fs::is_regular_file(manifest))
    refuse_shard(fmt::format("{} has no shard.json: not the output of smp sweep --shard", folder));
  return {folder, shard_manifest_of_text(
                      shard_file_text(manifest, kMaxManifestBytes, "a shard's shard.json"),
                      manifest.string())};
}

ShardManifest shard_manifest_of_text(const std::string& text, const std::string& name) {
  json::Json j;
  try {
    j = json::Json::parse(text);
  } catch (const json::Json::exception& e) {  // a parse error, or a number past a double's
    refuse_shard(fmt::format("{}: not JSON: {}", name, e.what()));
  }
  return manifest_of(j, name);
}

SweepDefinition sweep_of_shard(const ShardOutput& shard) {
  const ShardManifest& m = shard.manifest;
  if (sha256_hex(m.sweep_text) != m.file_sha256)
    refuse_shard(fmt::format(
        "{}/shard.json: its sweep_text is not the file whose sha256 it records", shard.folder));
  SweepLoad loaded = load_sweep_text(m.sweep_text, m.file);
  if (!loaded.sweep)
    refuse_shard(fmt::format("{}/shard.json: its sweep file does not load: {}", shard.folder,
                             loaded.diagnostics.text()));
  SweepDefinition sweep = *loaded.sweep;
  sweep.trials = m.trials;
  if (sweep.total_trials() != m.total_trials)
    refuse_shard(fmt::format("{}/shard.json: {} trials, the sweep file makes {}", shard.folder,
                             m.total_trials, sweep.total_trials()));
  return sweep;
}

ShardRows read_shard_rows(const SweepDefinition& sweep, const ShardOutput& shard) {
  const fs::path csv = fs::path(shard.folder) / "results.csv";
  if (!fs::is_regular_file(csv)) refuse_shard(fmt::format("{} has no results.csv", shard.folder));
  const std::string text = shard_file_text(csv, kMaxResultsCsvBytes, "a shard's results.csv");
  ShardRows rows;
  rows.table = parse_results_csv(text, csv.string());
  rows.results = trial_results_of(sweep, rows.table, csv.string());
  // A row repeated is named, with the lines of both (the trial lists alone read the same).
  std::map<std::size_t, std::size_t> line_of;  // trial -> its first row's line
  for (std::size_t r = 0; r < rows.results.size(); ++r) {
    const std::size_t trial = rows.results[r].values.index;
    const auto [seen, first] = line_of.emplace(trial, rows.table.row_lines[r]);
    if (!first)
      refuse_shard(fmt::format("{}:{}: trial {} again (its row is also at line {})", csv.string(),
                               rows.table.row_lines[r], trial, seen->second));
  }
  const TrialShard& k = shard.manifest.shard;
  const std::size_t share = k.trials(sweep.total_trials());
  bool theirs = rows.results.size() == share;
  for (std::size_t i = 0; theirs && i < share; ++i)
    theirs = rows.results[i].values.index == k.trial(i);
  if (!theirs)
    refuse_shard(fmt::format("{} holds trials {}, shard {} is trials {}", csv.string(),
                             rows.table.trial_ranges(), shard_name(k),
                             shard_trials_text(k, sweep.total_trials())));
  std::string again = csv_line(rows.table.columns);
  for (const auto& row : rows.table.rows) again += csv_line(row);
  if (again != text)
    refuse_shard(fmt::format("{}: its rows do not write back to the same bytes (edited by hand?)",
                             csv.string()));
  // Rows that read and write back well may still have been edited (a result, a peak force).
  if (sha256_hex(text) != shard.manifest.results_sha256)
    refuse_shard(
        fmt::format("{} is not the results.csv its shard.json records (its sha256 "
                    "differs): its rows were edited or replaced since the shard wrote "
                    "them",
                    csv.string()));
  return rows;
}

}  // namespace smp::montecarlo
