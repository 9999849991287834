#pragma once
// A skill file as written (pass 1's output, see passes.h): its sections as plain structs of YAML
// nodes and names, each with its place. Nothing here is resolved yet: no primitive type, state or
// instance name, unit or `$parameter` has been looked up. Private to the loader.
// The nodes are yaml-cpp's references into the document: copy them, never assign one over
// another (YAML::Node::operator= rewrites the document).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "smp/config/value_reader.h"
#include "smp/skill/definition.h"

namespace smp::skill {

// One parameter (or binding) of an instance: `name` is the primitive type's parameter or port,
// `shown` the key as the file wrote it, for messages ("after" for a timeout's "duration").
struct ParamSchema {
  std::string name;
  std::string shown;
  YAML::Node key_node, value;
};

// A primitive instance: one of the file's `primitives:`, a `sensing:` stage, or (after desugar)
// the hidden instance behind a state's `timeout:` or `distance:`.
struct PrimitiveSchema {
  InstanceRole role = InstanceRole::kPrimitive;
  std::string name;               // "edge", "sensing.tare", "seek/timeout"
  std::string what;               // how messages name it: "primitive 'edge'", "sensing 'tare'"
  YAML::Node name_node;           // its key: where it is declared
  std::string type;               // as written ("" when the type is not a scalar)
  YAML::Node type_node;           // the `type:` value (primitives only)
  std::vector<ParamSchema> body;  // every other key, in file order: parameters and bindings
};

enum class TransitionKind { kEvent, kTimeout, kDistance };

// One way out of a state, in declaration order. As parsed: `on:` entries are kEvent (instance
// and event split at the first '.'), `timeout:` and `distance:` keep their fields in `limit`.
// After desugar every transition is a kEvent, the sugared ones on a hidden instance.
struct TransitionSchema {
  TransitionKind kind = TransitionKind::kEvent;
  std::string label;             // "edge.contact", "seek/timeout": the record's and messages' name
  std::string instance;          // "edge" (kEvent)
  std::string event;             // "contact" (kEvent)
  bool hidden = false;           // `instance` is a hidden instance (desugared), not a user's
  YAML::Node key_node;           // its key: the transition's place
  std::optional<YAML::Node> to;  // the target state's node; none when missing (reported)
  std::string to_what;           // how messages name the target: "state 's': 'on': 'edge.contact'"
  std::optional<YAML::Node> when;  // none when not written
  std::string when_what;           // how messages name `when`
  std::vector<ParamSchema> limit;  // kTimeout / kDistance: their fields other than `to`
};

struct StateSchema {
  std::string name;
  YAML::Node name_node;
  std::vector<YAML::Node> run;          // the names the file's `run:` lists
  std::vector<std::string> hidden_run;  // hidden instances it runs too (after desugar)
  std::vector<TransitionSchema> transitions;
  bool final = false;  // `final:` was success or failure
  bool success = false;
  std::string reason;
};

// A `parameters:` entry (a value other entries name as `$name`).
struct SkillParameterSchema {
  std::string name;
  YAML::Node value;
};

struct SkillFileSchema {
  std::string name;
  std::string description;
  std::optional<YAML::Node> settings;  // none when the file has none
  std::vector<SkillParameterSchema> parameters;
  std::vector<PrimitiveSchema> sensing;     // in chain order as written
  std::vector<PrimitiveSchema> primitives;  // user instances, then (after desugar) hidden ones
  std::vector<StateSchema> states;
  std::optional<YAML::Node> initial;  // none when missing (reported)
};

}  // namespace smp::skill
