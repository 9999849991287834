// Pass 3d: the state graph of a definition whose names all resolved. States the initial one never
// leads to are warned about, and so is a state with a way out but no timeout (if none of its
// events comes, the skill waits there until the run's time limit); a state that is neither
// final nor has a transition is an error.
#include <fmt/format.h>

#include <deque>

#include "passes.h"

namespace smp::skill {
namespace {

// A transition on a timeout's event (only the timeout primitive raises it): the state's
// `timeout:` or a timeout primitive it runs.
bool has_timeout(const StateDef& s) {
  for (const TransitionDef& t : s.transitions)
    if (t.event == Event::kTimeout) return true;
  return false;
}

}  // namespace

void check_graph(const SkillDefinition& def, Diagnostics& d) {
  std::vector<bool> reached(def.states.size(), false);
  std::deque<std::size_t> queue{def.initial};
  reached[def.initial] = true;
  while (!queue.empty()) {
    const std::size_t s = queue.front();
    queue.pop_front();
    for (const TransitionDef& t : def.states[s].transitions) {
      if (!reached[t.target]) reached[t.target] = true, queue.push_back(t.target);
    }
  }
  for (std::size_t i = 0; i < def.states.size(); ++i) {
    const StateDef& s = def.states[i];
    if (!reached[i]) {
      d.warning(s.where, fmt::format("state '{}' is unreachable from the initial state '{}'",
                                     s.name, def.states[def.initial].name));
    }
    if (!s.final && !s.transitions.empty() && !has_timeout(s)) {
      d.warning(s.where, fmt::format("state '{}' has no timeout: if none of its events comes, the "
                                     "skill waits in it until the run's time limit (give it "
                                     "'timeout: {{after: ..., to: ...}}')",
                                     s.name));
    }
    if (!s.final && s.transitions.empty()) {
      d.error(s.where, fmt::format("state '{}' is not final and has no way out: give it 'on', "
                                   "'timeout' or 'distance' transitions, or 'final'",
                                   s.name));
    }
  }
}

}  // namespace smp::skill
