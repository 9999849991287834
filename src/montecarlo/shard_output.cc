#include "smp/montecarlo/shard_output.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "smp/montecarlo/file_digest.h"
#include "smp/montecarlo/results_rows.h"

namespace smp::montecarlo {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse_shard(const std::string& message) { throw MergeRefused(message); }

// The file's whole text ("" when it cannot be read).
std::string shard_file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

ShardOutput read_shard_output(const std::string& folder) {
  if (!fs::is_directory(folder))
    refuse_shard(fmt::format("no folder {}: name a shard's output folder", folder));
  const fs::path manifest = fs::path(folder) / "shard.json";
  if (!fs::is_regular_file(manifest))
    refuse_shard(fmt::format("{} has no shard.json: not the output of smp sweep --shard", folder));
  json::Json j;
  try {
    j = json::Json::parse(shard_file_text(manifest));
  } catch (const json::Json::parse_error& e) {
    refuse_shard(fmt::format("{}: not JSON: {}", manifest.string(), e.what()));
  }
  return {folder, manifest_of(j, manifest.string())};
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
  const std::string text = shard_file_text(csv);
  ShardRows rows;
  rows.table = parse_results_csv(text, csv.string());
  rows.results = trial_results_of(sweep, rows.table, csv.string());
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
  return rows;
}

}  // namespace smp::montecarlo
