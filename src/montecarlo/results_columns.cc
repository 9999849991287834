#include "smp/montecarlo/results_columns.h"

#include "smp/montecarlo/sweep_file.h"

namespace smp::montecarlo {

std::vector<std::string> results_columns(const SweepDefinition& sweep) {
  std::vector<std::string> names = {std::string(kTrialColumn), std::string(kSeedColumn)};
  for (const SweptParameter& p : sweep.parameters) names.push_back(p.name);
  for (const ResultColumn& c : kOutcomeColumns) names.emplace_back(c.name);
  return names;
}

std::optional<CellKind> column_kind(const SweepDefinition& sweep, std::string_view name) {
  if (name == kTrialColumn || name == kSeedColumn) return CellKind::kWhole;
  for (const SweptParameter& p : sweep.parameters)
    if (p.name == name) return CellKind::kDrawn;
  for (const ResultColumn& c : kOutcomeColumns)
    if (c.name == name) return c.kind;
  return std::nullopt;
}

}  // namespace smp::montecarlo
