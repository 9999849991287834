// Pass 3d: the state graph of a definition whose names all resolved. States the initial one never
// leads to are warned about; a state that is neither final nor has a transition is an error.
#include <fmt/format.h>

#include <deque>

#include "passes.h"

namespace smp::config {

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
    if (!s.final && s.transitions.empty()) {
      d.error(s.where, fmt::format("state '{}' is not final and has no way out: give it 'on', "
                                   "'timeout' or 'distance' transitions, or 'final'",
                                   s.name));
    }
  }
}

}  // namespace smp::config
