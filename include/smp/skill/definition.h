#pragma once
// A skill as the loader leaves it: validated, every name resolved to an index, every quantity
// in SI. Nothing here is looked up by string in the control cycle; the machine is built from it.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "smp/primitives/primitive.h"
#include "smp/diagnostics/diagnostics.h"

namespace smp::skill {

// What an instance is in the file: one of its `primitives:`, a stage of its `sensing:` chain,
// or the hidden instance behind a state's `timeout:` or `distance:`.
enum class InstanceRole { kPrimitive, kSensing, kHidden };

// A named primitive instance: its type, the parameters the file gave (SI), and the instances
// its ports read (same order as the type's ports that have an instance_type).
struct InstanceDef {
  std::string name;                    // "edge"; hidden ones are "STATE/timeout", "STATE/distance"
  const PrimitiveInfo* info = nullptr;
  Location where;
  std::vector<std::pair<std::size_t, ParamValue>> values;  // (index into info->params, value)
  std::vector<std::size_t> bindings;   // instance indices
  InstanceRole role = InstanceRole::kPrimitive;
};

struct TransitionDef {
  std::size_t instance = 0;  // whose event
  Event event = Event::kContact;
  std::size_t target = 0;    // state index
  Location where;
  std::string label;         // "edge.contact", for the record and messages (not used in the cycle)
};

struct StateDef {
  std::string name;
  Location where;
  std::vector<std::size_t> run;             // instances active in this state
  std::vector<TransitionDef> transitions;   // in declaration order: the first raised one fires
  bool final = false;
  bool success = false;                     // final states only
  std::string reason;                       // final states only
};

// The sensing chain between the robot and the primitives: raw -> gravity -> tare -> low-pass.
struct SensingDef {
  bool gravity = false;
  InstanceDef gravity_compensation;
  bool tare = false;
  InstanceDef tare_def;
  bool low_pass = false;
  InstanceDef low_pass_def;
};

struct SkillDefinition {
  std::string name;
  std::string description;
  std::string file;
  double control_period = 1e-3;        // s
  int max_transitions_per_cycle = 1;   // transitions taken in one cycle at most
  double bumpless_time = 0.05;         // s, time constant of the accommodation switch blend
  // The skill inserts a part: its success claims the part seated, which ground truth judges
  // (false: a skill that only moves the tool, as skills/identify_servo.yaml, has no goal).
  bool insertion = true;
  SensingDef sensing;
  std::vector<InstanceDef> instances;
  std::vector<StateDef> states;
  std::size_t initial = 0;
};

}  // namespace smp::skill
