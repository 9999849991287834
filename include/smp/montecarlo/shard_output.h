#pragma once
// A shard's output folder (`smp sweep FILE --shard K/N --out DIR`) read back for `smp sweep
// merge` (docs/scale-out.md): its shard.json, the sweep it ran, its results.csv's rows, each
// checked on its own. What the shards must agree on is shard_checks.h's. Reporting code.
#include <stdexcept>
#include <string>
#include <vector>

#include "smp/montecarlo/results_table.h"
#include "smp/montecarlo/shard_manifest.h"
#include "smp/montecarlo/sweep_file.h"
#include "smp/montecarlo/sweep_report.h"

namespace smp::montecarlo {

// A merge refused: what() is the whole message, naming the shard folders (`smp sweep merge`
// prints it as its error and exits 2). Nothing has been written when it is thrown.
class MergeRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A shard's output folder and its shard.json.
struct ShardOutput {
  std::string folder;  // as given
  ShardManifest manifest;
};

// The folder's shard.json. @throw MergeRefused "no folder DIR: ...", "DIR has no shard.json:
// not the output of smp sweep --shard", "DIR/shard.json: not JSON: ..."; std::runtime_error
// from manifest_of for a field missing or of the wrong type.
ShardOutput read_shard_output(const std::string& folder);
// A shard.json's text (`name` stands for the file in messages). @throw MergeRefused "NAME: not
// JSON: ..."; std::runtime_error from manifest_of.
ShardManifest shard_manifest_of_text(const std::string& text, const std::string& name);

// The sweep as the shard ran it: loaded from the text its shard.json recorded, with its trial
// count. @throw MergeRefused when the text is not the file whose digest it records, does not
// load, or makes another number of trials.
SweepDefinition sweep_of_shard(const ShardOutput& shard);

// A shard's results.csv: its table and the trials' results read back from it (results_rows.h).
struct ShardRows {
  ResultsTable table;
  std::vector<TrialResult> results;
};
// The shard's results.csv, which must hold exactly its trials, in order, each a row of `sweep`,
// and be exactly what its rows write again (so the merged file is the unsharded one's bytes).
// @throw MergeRefused "DIR has no results.csv", "DIR/results.csv holds trials 1, 4, shard 3/3 is
// trials 2, 5", "...: its rows do not write back to the same bytes (edited by hand?)";
// std::runtime_error "DIR/results.csv:LINE: ..." from parse_results_csv and trial_results_of.
ShardRows read_shard_rows(const SweepDefinition& sweep, const ShardOutput& shard);

}  // namespace smp::montecarlo
