#include "sweep_compare.h"

#include <fmt/format.h>

#include <filesystem>
#include <optional>

#include "cli_support.h"
#include "smp/montecarlo/results_table.h"
#include "smp/montecarlo/sweep_compare.h"

namespace smp::cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kCompare = "sweep compare";

// DIR/results.csv read; nothing (and the reason printed) when DIR is not a sweep's output.
std::optional<montecarlo::ResultsTable> compared_results(const std::string& dir) {
  try {
    return montecarlo::read_results_csv((fs::path(dir) / "results.csv").string());
  } catch (const std::exception& e) {
    print_error(kCompare, fmt::format("{} (name the output folder of a smp sweep)", e.what()));
    return std::nullopt;
  }
}

}  // namespace

CLI::App* add_sweep_compare(CLI::App& sweep, SweepCompareArgs& a) {
  CLI::App* c = sweep.add_subcommand(
      "compare", "compare runs of the same trials (e.g. at two timesteps) with a reference run");
  c->add_option("reference", a.reference, "the reference run's output folder (results.csv)")
      ->required();
  c->add_option("others", a.others, "the output folders of the runs to compare with it")
      ->required();
  c->add_option("--markdown", a.markdown, "also write the table to this file");
  return c;
}

int sweep_compare(const SweepCompareArgs& a) {
  const auto reference = compared_results(a.reference);
  if (!reference) return kExitBadInput;
  std::vector<montecarlo::SweepComparison> comparisons;
  for (const std::string& dir : a.others) {
    const auto other = compared_results(dir);
    if (!other) return kExitBadInput;
    try {
      comparisons.push_back(montecarlo::compare_runs(*reference, a.reference, *other, dir));
    } catch (const std::runtime_error& e) {
      print_error(kCompare, e.what());
      return kExitBadInput;
    }
  }
  const std::string table = montecarlo::comparison_markdown(comparisons);
  fmt::print("{}", table);
  bool differs = false;
  for (const montecarlo::SweepComparison& c : comparisons) {
    std::string columns;
    for (const std::string& n : c.differing_columns) columns += (columns.empty() ? "" : ", ") + n;
    fmt::print(
        "{}: {} {} over {} trials (drawn differently: {}): {}\n", c.other.name,
        c.indistinguishable() ? "the same as" : "DIFFERS from", a.reference, c.trials,
        columns.empty() ? "nothing" : columns,
        c.indistinguishable()
            ? "no test tells them apart at 5 %"
            : fmt::format("success p = {:.3g}, goal times p = {:.3g}, peak forces p = {:.3g}",
                          c.success_p, c.goal_time.p_value, c.peak_force.p_value));
    differs = differs || !c.indistinguishable();
  }
  if (!a.markdown.empty()) write_file(a.markdown, table);
  return differs ? kExitFailure : kExitSuccess;
}

}  // namespace smp::cli
