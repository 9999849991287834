#pragma once
// A skill's state machine as a picture (Graphviz): its states (what each runs), the initial one,
// the transitions labelled by their events (a state's timeout as "after 10 s", its distance as
// "4.2 mm down"), the final states marked success (green) or failure (red). With a sweep's
// counts, each transition also says how many trials took it, drawn thicker the more did, and a
// transition no trial took is grey and dashed: where a skill fails shows at a glance. Setup and
// reporting only, never in a cycle.
#include <cstddef>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>

#include "smp/skill/definition.h"

namespace smp::report {

// Graphviz's `dot` missing or failing (not a fault of the skill).
class GraphvizError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How many trials took each transition, by (from state, to state, event as the run summary
// names it: "edge.contact", "find_edge/timeout.timeout"), over `trials` trials.
struct TransitionCounts {
  std::map<std::tuple<std::string, std::string, std::string>, std::size_t> taken;
  std::size_t trials = 0;
};

// The machine as DOT text (counts: nullptr for the plain graph).
std::string skill_dot(const skill::SkillDefinition& skill,
                      const TransitionCounts* counts = nullptr);

// The DOT text drawn by `dot` into `out` as `format` ("svg" or "png"), written whole or not at
// all. @throw GraphvizError with dot's own message.
void render_dot(const std::string& dot_text, const std::filesystem::path& out,
                std::string_view format);

}  // namespace smp::report
