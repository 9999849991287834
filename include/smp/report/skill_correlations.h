#pragma once
// The goal figures' view of a skill (report/figures.h): its correlation instances, each with the
// threshold and crossing the skill gives it and the axis of the dither it correlates, and the
// skill a trace was recorded with, rebuilt from the skill file its header holds (`# skill-file:`
// lines, docs/trace.md) with the recorded skill-parameter `# set:` overrides applied, as `smp
// replay` rebuilds it. Reporting only: strings and allocation are fine here.
#include <optional>
#include <string>
#include <vector>

#include "smp/skill/definition.h"
#include "smp/trace/trace_reader.h"

namespace smp::report {

struct SkillCorrelation {
  std::string instance;      // "mated"
  std::string column;        // its trace column, "mated.value"
  double threshold = 0.95;   // 1, the value of C that recognises the goal
  bool below = true;         // goal when C goes below the threshold (crossing: below), else above
  std::string dither;        // the dither instance whose command it correlates ("wiggle")
  std::optional<char> axis;  // 'x', 'y' or 'z': the dither's largest linear amplitude component
                             // (in the dither's frame); none for a purely angular dither
};

// Every instance of type `correlation` in `skill`, in the skill's instance order.
std::vector<SkillCorrelation> skill_correlations(const skill::SkillDefinition& skill);

// The skill a trace was recorded with: nothing when the header holds no skill file (a trace of
// an older smp, or one made by hand) or when the stored skill, with the stored overrides, does
// not load (then *why, if given, holds the first error).
std::optional<skill::SkillDefinition> trace_skill(const Trace& trace, std::string* why = nullptr);

}  // namespace smp::report
