// Pass 1: the YAML into a SkillFileSchema. Only the structure is checked here: mappings, known
// and required keys, names that are identifiers, the shape of run lists and transitions.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "passes.h"

namespace smp::skill {
namespace {

const std::vector<std::string> kTopKeys{"skill",   "description", "settings", "parameters",
                                        "sensing", "primitives",  "states",   "initial"};
const std::vector<std::string> kStateKeys{"run",   "on",     "timeout",    "distance",
                                          "final", "reason", "description"};
const std::vector<std::string> kTimeoutKeys{"after", "to"};
const std::vector<std::string> kDistanceKeys{"beyond", "direction", "frame", "to"};

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

bool identifier(const config::MapEntry& e, const std::string& what, SkillFileContext& c) {
  if (is_identifier(e.key)) return true;
  c.values.error(e.key_node, fmt::format("{} name '{}' must be letters, digits and '_', not "
                                         "starting with a digit",
                                         what, e.key));
  return false;
}

const config::MapEntry* find_key(const std::vector<config::MapEntry>& entries,
                                 const std::string& key) {
  const auto it = std::find_if(entries.begin(), entries.end(),
                               [&](const config::MapEntry& e) { return e.key == key; });
  return it == entries.end() ? nullptr : &*it;
}

std::vector<ParamSchema> fields_of(const std::vector<config::MapEntry>& entries) {
  std::vector<ParamSchema> v;
  for (const config::MapEntry& e : entries) v.push_back({e.key, e.key, e.key_node, e.value});
  return v;
}

std::vector<SkillParameterSchema> parse_parameters(const YAML::Node& n, SkillFileContext& c) {
  std::vector<SkillParameterSchema> parameters;
  const auto entries = c.values.mapping(n, "parameters");
  if (!entries) return parameters;
  for (const config::MapEntry& e : *entries) {
    if (!identifier(e, "parameter", c)) continue;
    if (!e.value.IsScalar() && !e.value.IsSequence()) {
      c.values.error(e.value, fmt::format("parameter '{}': expected a value (a number, a quantity, "
                                          "true/false, a name or a list), got {}",
                                          e.key, e.value.IsMap() ? "a mapping" : "nothing"));
      continue;
    }
    parameters.push_back({e.key, e.value});
  }
  return parameters;
}

std::vector<PrimitiveSchema> parse_sensing(const YAML::Node& n, SkillFileContext& c) {
  std::vector<PrimitiveSchema> stages;
  const auto entries = c.values.mapping(n, "sensing");
  if (!entries) return stages;
  c.values.unknown_keys(*entries, kSensingStages, "sensing");
  for (const config::MapEntry& e : *entries) {
    if (std::find(kSensingStages.begin(), kSensingStages.end(), e.key) == kSensingStages.end()) {
      continue;
    }
    const std::string what = "sensing '" + e.key + "'";
    const auto params = c.values.mapping(e.value, what);
    if (!params) continue;
    stages.push_back({InstanceRole::kSensing, "sensing." + e.key, what, e.key_node, e.key,
                      YAML::Node(), fields_of(*params)});
  }
  return stages;
}

std::vector<PrimitiveSchema> parse_primitives(const YAML::Node& n, SkillFileContext& c) {
  std::vector<PrimitiveSchema> primitives;
  const auto entries = c.values.mapping(n, "primitives");
  if (!entries) return primitives;
  if (entries->empty()) c.values.error(n, "primitives: a skill needs at least one primitive");
  for (const config::MapEntry& e : *entries) {
    if (!identifier(e, "primitive", c)) continue;
    const std::string what = fmt::format("primitive '{}'", e.key);
    const auto body = c.values.mapping(e.value, what);
    if (!body) continue;
    const config::MapEntry* type = find_key(*body, "type");
    if (type == nullptr) {
      c.values.error(e.key_node, fmt::format("{}: missing required key 'type' (one of {})", what,
                                             one_of(user_primitive_types())));
      continue;
    }
    PrimitiveSchema p{InstanceRole::kPrimitive,
                      e.key,
                      what,
                      e.key_node,
                      type->value.IsScalar() ? type->value.Scalar() : "",
                      type->value,
                      {}};
    for (const config::MapEntry& b : *body) {
      if (&b != type) p.body.push_back({b.key, b.key, b.key_node, b.value});
    }
    primitives.push_back(std::move(p));
  }
  return primitives;
}

std::vector<YAML::Node> parse_run(const YAML::Node& n, const std::string& what,
                                  SkillFileContext& c) {
  std::vector<YAML::Node> items;
  if (n.IsScalar()) {
    items.push_back(n);
  } else if (n.IsSequence()) {
    for (const auto& x : n) items.push_back(x);
  } else {
    c.values.error(n, fmt::format("{}: 'run' expects a list of primitive names", what));
  }
  return items;
}

// `on:` entries: "PRIMITIVE.EVENT: target" or "PRIMITIVE.EVENT: {to: target, when: BOOL}".
void parse_event_transitions(const YAML::Node& n, SkillFileContext& c, StateSchema& state) {
  const std::string what = fmt::format("state '{}': 'on'", state.name);
  const auto entries = c.values.mapping(n, what);
  if (!entries) return;
  for (const config::MapEntry& e : *entries) {
    const auto dot = e.key.find('.');
    if (dot == std::string::npos) {
      c.values.error(e.key_node, fmt::format("{}: '{}' should be PRIMITIVE.EVENT, e.g. "
                                             "'edge.contact'",
                                             what, e.key));
      continue;
    }
    TransitionSchema t;
    t.label = e.key;
    t.instance = e.key.substr(0, dot);
    t.event = e.key.substr(dot + 1);
    t.key_node = e.key_node;
    t.to_what = what + ": '" + e.key + "'";
    t.when_what = t.to_what + ": 'when'";
    if (!e.value.IsMap()) {
      t.to = e.value;
    } else if (const auto fields = c.values.mapping(e.value, t.to_what)) {
      c.values.unknown_keys(*fields, {"to", "when"}, t.to_what);
      if (const config::MapEntry* to = find_key(*fields, "to")) t.to = to->value;
      if (const config::MapEntry* when = find_key(*fields, "when")) t.when = when->value;
      if (!t.to) c.values.error(e.key_node, t.to_what + ": missing required key 'to'");
    }
    state.transitions.push_back(std::move(t));
  }
}

// `timeout: {after, to}` or `distance: {beyond, direction, frame, to}`, kept as written.
void parse_limit_transition(const config::MapEntry& b, SkillFileContext& c, StateSchema& state) {
  const bool timeout = b.key == "timeout";
  const std::string what = fmt::format("state '{}': '{}'", state.name, b.key);
  const auto fields = c.values.mapping(b.value, what);
  if (!fields) return;
  const std::vector<std::string>& allowed = timeout ? kTimeoutKeys : kDistanceKeys;
  c.values.unknown_keys(*fields, allowed, what);
  TransitionSchema t;
  t.kind = timeout ? TransitionKind::kTimeout : TransitionKind::kDistance;
  t.label = state.name + "/" + b.key;
  t.key_node = b.key_node;
  t.to_what = what + ": 'to'";
  for (const config::MapEntry& f : *fields) {
    if (f.key == "to") {
      t.to = f.value;
    } else if (std::find(allowed.begin(), allowed.end(), f.key) != allowed.end()) {
      t.limit.push_back({f.key, f.key, f.key_node, f.value});
    }
  }
  if (!find_key(*fields, timeout ? "after" : "beyond")) {
    c.values.error(b.key_node, fmt::format("{}: missing required key '{}'", what,
                                           timeout ? "after" : "beyond"));
  }
  if (!fields->empty() && !t.to) {
    c.values.error(b.key_node, fmt::format("{}: missing required key 'to'", what));
  }
  state.transitions.push_back(std::move(t));
}

void parse_state(const YAML::Node& n, SkillFileContext& c, StateSchema& state) {
  const std::string what = fmt::format("state '{}'", state.name);
  const auto body = c.values.mapping(n, what);
  if (!body) return;
  c.values.unknown_keys(*body, kStateKeys, what);
  for (const config::MapEntry& b : *body) {
    if (b.key == "run") {
      state.run = parse_run(b.value, what, c);
    } else if (b.key == "final") {
      const std::string v = b.value.IsScalar() ? b.value.Scalar() : "";
      if (v != "success" && v != "failure") {
        c.values.error(b.value, fmt::format("{}: 'final' expects 'success' or 'failure'{}", what,
                                            did_you_mean(v, {"success", "failure"})));
        continue;
      }
      state.final = true;
      state.success = v == "success";
    } else if (b.key == "reason") {
      if (auto t = c.values.text(b.value, what + ": 'reason'")) state.reason = *t;
    }
  }
  // Transitions, in declaration order.
  for (const config::MapEntry& b : *body) {
    if (b.key == "on") parse_event_transitions(b.value, c, state);
    if (b.key == "timeout" || b.key == "distance") parse_limit_transition(b, c, state);
  }
}

std::vector<StateSchema> parse_states(const YAML::Node& n, SkillFileContext& c) {
  std::vector<StateSchema> states;
  const auto entries = c.values.mapping(n, "states");
  if (!entries) return states;
  if (entries->empty()) c.values.error(n, "states: a skill needs at least one state");
  std::vector<YAML::Node> bodies;
  for (const config::MapEntry& e : *entries) {
    if (!identifier(e, "state", c)) continue;
    states.push_back({e.key, e.key_node, {}, {}, {}, false, false, ""});
    bodies.push_back(e.value);
  }
  for (std::size_t i = 0; i < states.size(); ++i) parse_state(bodies[i], c, states[i]);
  return states;
}

}  // namespace

std::optional<SkillFileSchema> parse_skill_file(const YAML::Node& root, SkillFileContext& c) {
  if (!root.IsMap()) {
    c.diagnostics.error({c.file, 1, 1},
                        "a skill file is a mapping with the keys 'skill', "
                        "'primitives', 'states' and 'initial'");
    return std::nullopt;
  }
  const auto top = c.values.mapping(root, "skill file");
  if (!top) return std::nullopt;
  c.values.unknown_keys(*top, kTopKeys, "skill file");
  for (const char* required : {"skill", "primitives", "states", "initial"}) {
    if (find_key(*top, required) == nullptr) {
      c.diagnostics.error({c.file, 1, 1},
                          fmt::format("skill file: missing required key '{}'", required));
    }
  }
  SkillFileSchema s;
  if (const config::MapEntry* e = find_key(*top, "skill")) {
    if (auto name = c.values.text(e->value, "skill")) s.name = *name;
  }
  if (const config::MapEntry* e = find_key(*top, "description")) {
    if (auto text = c.values.text(e->value, "description")) s.description = *text;
  }
  if (const config::MapEntry* e = find_key(*top, "settings")) s.settings = e->value;
  if (const config::MapEntry* e = find_key(*top, "parameters"))
    s.parameters = parse_parameters(e->value, c);
  if (const config::MapEntry* e = find_key(*top, "sensing")) s.sensing = parse_sensing(e->value, c);
  if (const config::MapEntry* e = find_key(*top, "primitives")) {
    s.primitives = parse_primitives(e->value, c);
  }
  if (const config::MapEntry* e = find_key(*top, "states")) s.states = parse_states(e->value, c);
  if (const config::MapEntry* e = find_key(*top, "initial")) s.initial = e->value;
  return s;
}

}  // namespace smp::skill
