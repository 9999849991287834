// Pass 3c: the states' names resolved. Run lists name the user's instances, transitions name an
// instance that runs in the state and an event it raises, targets and `initial` name states;
// final states run nothing and say why they end.
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "passes.h"

namespace smp::skill {
namespace {

class StateResolver {
 public:
  StateResolver(const SkillFileSchema& schema, SkillFileContext& c, SkillDefinition& def)
      : c_(c), def_(def), names_(user_instance_names(def)) {
    for (const StateSchema& s : schema.states) {
      states_[s.name] = def.states.size();
      def.states.push_back({s.name, c.values.loc(s.name_node), {}, {}, false, false, ""});
    }
    for (const auto& [name, _] : states_) state_names_.push_back(name);
  }

  void resolve(const StateSchema& s, StateDef& state);
  std::optional<std::size_t> target(const YAML::Node& n, const std::string& what);

 private:
  void run_list(const StateSchema& s, StateDef& state);
  void transition(const TransitionSchema& t, StateDef& state);
  void final_rules(const StateDef& state);
  std::optional<std::size_t> instance_of(const TransitionSchema& t, const std::string& what);

  SkillFileContext& c_;
  SkillDefinition& def_;
  std::vector<std::string> names_;             // the user's instance names, for hints
  std::map<std::string, std::size_t> states_;  // name -> index
  std::vector<std::string> state_names_;       // sorted, for hints
};

std::optional<std::size_t> hidden_instance(const SkillDefinition& def, const std::string& name) {
  for (std::size_t i = 0; i < def.instances.size(); ++i) {
    if (def.instances[i].role == InstanceRole::kHidden && def.instances[i].name == name) return i;
  }
  return std::nullopt;
}

void StateResolver::run_list(const StateSchema& s, StateDef& state) {
  const std::string what = fmt::format("state '{}'", s.name);
  std::set<std::size_t> listed;
  for (const YAML::Node& item : s.run) {
    const std::string name = item.IsScalar() ? item.Scalar() : "";
    const auto index = find_user_instance(def_, name);
    if (!index && c_.untyped.count(name)) continue;  // its type's error says it all
    if (!index) {
      c_.values.error(item, fmt::format("{}: undefined primitive '{}'{}", what, name,
                                        did_you_mean(name, names_)));
      continue;
    }
    if (!listed.insert(*index).second) {
      c_.values.error(item, fmt::format("{}: primitive '{}' is listed twice", what, name));
      continue;
    }
    state.run.push_back(*index);
  }
  // The hidden instances of its timeout and distance, after the listed ones.
  for (const std::string& name : s.hidden_run) {
    if (const auto index = hidden_instance(def_, name)) state.run.push_back(*index);
  }
}

// The instance whose event the transition waits for: it exists, raises it, and runs here.
std::optional<std::size_t> StateResolver::instance_of(const TransitionSchema& t,
                                                      const std::string& what) {
  const auto index =
      t.hidden ? hidden_instance(def_, t.instance) : find_user_instance(def_, t.instance);
  if (!index && !t.hidden && c_.untyped.count(t.instance)) return std::nullopt;
  if (!index) {
    c_.values.error(t.key_node, fmt::format("{}: undefined primitive '{}'{}", what, t.instance,
                                            did_you_mean(t.instance, names_)));
    return std::nullopt;
  }
  return index;
}

void StateResolver::transition(const TransitionSchema& t, StateDef& state) {
  const std::string what = fmt::format("state '{}': 'on'", state.name);
  const auto index = instance_of(t, what);
  if (!index) return;
  const InstanceDef& inst = def_.instances[*index];
  const std::vector<std::string> raised = event_names(inst.info->events);
  const auto ev = event_from_name(t.event);
  if (!ev || !inst.info->events.contains(*ev)) {
    const std::string hint = did_you_mean(t.event, raised);
    c_.values.error(t.key_node,
                    fmt::format("{}: a {} never raises '{}'{}", what, inst.info->type, t.event,
                                raised.empty() ? "; it raises no events"
                                : hint.empty() ? "; it raises " + one_of(raised)
                                               : hint));
    return;
  }
  if (std::find(state.run.begin(), state.run.end(), *index) == state.run.end()) {
    c_.values.error(t.key_node, fmt::format("{}: primitive '{}' does not run in this state, so "
                                            "'{}' cannot happen",
                                            what, t.instance, t.label));
    return;
  }
  bool enabled = true;
  if (t.when) enabled = c_.values.boolean(*t.when, t.when_what).value_or(true);
  if (!t.to) return;  // reported by parse
  const auto to = target(*t.to, t.to_what);
  if (to && enabled) {
    state.transitions.push_back({*index, *ev, *to, c_.values.loc(t.key_node), t.label});
  }
}

void StateResolver::final_rules(const StateDef& state) {
  const std::string what = fmt::format("state '{}'", state.name);
  if (!state.final) return;
  if (!state.run.empty()) {
    c_.diagnostics.error(state.where, fmt::format("{}: a final state runs no primitives and has "
                                                  "no transitions (the robot stops there)",
                                                  what));
  }
  if (!state.transitions.empty()) {
    c_.diagnostics.error(state.where,
                         fmt::format("{}: a final state cannot have transitions", what));
  }
  if (state.reason.empty()) {
    c_.diagnostics.error(state.where, fmt::format("{}: a final state needs a 'reason' (said when "
                                                  "the skill ends there)",
                                                  what));
  }
}

void StateResolver::resolve(const StateSchema& s, StateDef& state) {
  state.final = s.final;
  state.success = s.success;
  state.reason = s.reason;
  run_list(s, state);
  for (const TransitionSchema& t : s.transitions) transition(t, state);
  final_rules(state);
}

std::optional<std::size_t> StateResolver::target(const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) {
    c_.values.error(n, fmt::format("{}: expected a state name", what));
    return std::nullopt;
  }
  const auto it = states_.find(n.Scalar());
  if (it == states_.end()) {
    c_.values.error(n, fmt::format("{}: undefined state '{}'{}", what, n.Scalar(),
                                   did_you_mean(n.Scalar(), state_names_)));
    return std::nullopt;
  }
  return it->second;
}

}  // namespace

void resolve_states(const SkillFileSchema& schema, SkillFileContext& c, SkillDefinition& def) {
  StateResolver resolver(schema, c, def);
  for (std::size_t i = 0; i < schema.states.size(); ++i) {
    resolver.resolve(schema.states[i], def.states[i]);
  }
  if (schema.initial) {
    if (const auto t = resolver.target(*schema.initial, "initial")) def.initial = *t;
  }
}

}  // namespace smp::skill
