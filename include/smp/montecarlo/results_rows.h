#pragma once
// A sweep's results.csv read back into its trials' results (what `smp sweep merge` recomputes
// summary.json and the figures from, docs/scale-out.md), and its rows written again byte for byte.
// Reporting only: strings and allocation are fine here.
#include <string>
#include <vector>

#include "smp/montecarlo/results_table.h"
#include "smp/montecarlo/sweep_report.h"

namespace smp::montecarlo {

// One row per result, trial order of the table: the values sampled again from the sweep (each
// row's seed and parameter cells must be those), the summary's result, final state, ground truth
// (seated, insertion depth), goal time, simulated time and peak force, and the error of a trial
// that could not run. What results.csv does not hold (the transitions, the supervisor's fault) is
// left empty. `name` stands for the file in messages.
// @throw std::runtime_error "NAME:LINE: ..." for a header that is not this sweep's, a cell that
// does not read, a row that disagrees with the sweep (its seed, its values, its goal column).
std::vector<TrialResult> trial_results_of(const SweepDefinition& sweep, const ResultsTable& table,
                                          const std::string& name);

// The cells as one CSV line with its newline, quoted as results_csv quotes (a cell holding a
// comma, a quote or a newline): parse_results_csv's rows written again give the same bytes.
std::string csv_line(const std::vector<std::string>& cells);

}  // namespace smp::montecarlo
