#include "validate.h"

#include <fmt/format.h>

#include "cli_support.h"

namespace smp::cli {

int validate(const std::vector<std::string>& files, const std::vector<std::string>& sets) {
  const auto overrides = parse_sets("validate", sets);
  if (!overrides) return 2;
  int invalid = 0;
  for (const std::string& file : files) {
    const SkillLoad r = load_skill_file(file, *overrides);
    print_diagnostics(r.diagnostics);
    if (!r.skill) {
      ++invalid;
    } else {
      fmt::print("{}: ok ({}: {} primitives, {} states)\n", file, r.skill->name, r.skill->instances.size(),
                 r.skill->states.size());
    }
  }
  if (files.size() > 1) fmt::print("{} of {} files valid\n", files.size() - invalid, files.size());
  return invalid == 0 ? 0 : 2;
}

}  // namespace smp::cli
