// Pass 2: a state's `timeout:` becomes a hidden timeout instance "STATE/timeout" that the state
// runs, and a transition on its `timeout` event; `distance:` likewise a distance_limit
// "STATE/distance" and its `limit` event. The file's words map to the type's parameters.
#include <fmt/format.h>

#include "passes.h"

namespace smp::skill {
namespace {

// The type's parameter a sugar field sets: `after` is a timeout's duration, `beyond` a
// distance_limit's limit; `direction` and `frame` keep their names.
std::string parameter_of(const std::string& field) {
  if (field == "after") return "duration";
  if (field == "beyond") return "limit";
  return field;
}

PrimitiveSchema hidden_instance(const StateSchema& state, const TransitionSchema& t) {
  const bool timeout = t.kind == TransitionKind::kTimeout;
  PrimitiveSchema p;
  p.role = InstanceRole::kHidden;
  p.name = t.label;  // "STATE/timeout", "STATE/distance"
  p.what = fmt::format("state '{}': '{}'", state.name, timeout ? "timeout" : "distance");
  p.name_node = t.key_node;
  p.type = timeout ? "timeout" : "distance_limit";
  for (const ParamSchema& f : t.limit)
    p.body.push_back({parameter_of(f.shown), f.shown, f.key_node, f.value});
  return p;
}

}  // namespace

void desugar(SkillFileSchema& schema) {
  for (StateSchema& state : schema.states) {
    for (TransitionSchema& t : state.transitions) {
      if (t.kind == TransitionKind::kEvent) continue;
      const bool timeout = t.kind == TransitionKind::kTimeout;
      schema.primitives.push_back(hidden_instance(state, t));
      state.hidden_run.push_back(t.label);
      t.kind = TransitionKind::kEvent;
      t.instance = t.label;
      t.event = timeout ? "timeout" : "limit";
      t.hidden = true;
      t.limit.clear();
    }
  }
}

}  // namespace smp::skill
