#pragma once
// The skill loader's passes, in the order load_skill_text chains them (see docs/skill-files.md):
//   1 parse          YAML -> SkillFileSchema: the structure (mappings, keys, required sections)
//   2 desugar        `timeout:` / `distance:` -> hidden instances and transitions on their events
//   3 resolve        types and parameter values, then state and instance names, run lists,
//                    events and final-state rules -> SkillDefinition; reachability and ways out
//   4 bind           ports that read another instance: exists, right type, same state
//   5 trial-build    every instance and the sensing chain built once, to catch ParamErrors
// Each reports what it finds to the context's diagnostics and goes on (all errors, not only the
// first). Private to the loader.
#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "schema.h"
#include "smp/config/value_reader.h"
#include "smp/skill/definition.h"
#include "smp/skill/loader.h"

namespace smp::skill {

// One file's reading: its name for messages, the diagnostics, and the values reader that holds
// the skill's parameters (`$name`).
struct SkillFileContext {
  SkillFileContext(const std::string& file_name, Diagnostics& d)
      : file(file_name), diagnostics(d), values(file_name, d) {}
  std::string file;
  Diagnostics& diagnostics;
  config::ValueReader values;
  // The user's instances whose type did not resolve (its error is reported): a state or binding
  // that names one is not reported again, and the parameters its body names count as used.
  std::set<std::string> untyped;
};

// Where each parameter the file gave was written, (instance name, parameter) -> place: a
// trial-build ParamError is reported there.
using ParamPlaces = std::map<std::pair<std::string, std::string>, Location>;

// Pass 1. Nothing when the root is not a mapping (the file is then past reading).
std::optional<SkillFileSchema> parse_skill_file(const YAML::Node& root, SkillFileContext& c);

// Pass 2 (reports nothing: pass 1 checked the sugar's structure).
void desugar(SkillFileSchema& schema);

// Pass 3a, the `settings:` section: skill::read_skill_settings (smp/skill/skill_settings.h),
// the field table's reader. Then the file's skill parameters, then the command line's overrides of
// them, into c.values.
void read_skill_parameters(const std::vector<SkillParameterSchema>& parameters,
                           const std::vector<Override>& overrides, SkillFileContext& c);
// Pass 3b, types and parameter values: the sensing chain and every instance (hidden ones
// included) into def, with where each parameter was written.
void read_instances(const SkillFileSchema& schema, SkillFileContext& c, SkillDefinition& def,
                    ParamPlaces& places);
// Pass 3c, names: states, their run lists, transitions and final-state rules, and `initial`.
// def.instances must hold pass 3b's instances.
void resolve_states(const SkillFileSchema& schema, SkillFileContext& c, SkillDefinition& def);
// Pass 3d (on a definition without errors): unreachable states (warnings), states without a way
// out (errors).
void check_graph(const SkillDefinition& def, Diagnostics& d);

// Pass 4, the instances' bindings (def.instances[i].bindings) and that each bound instance runs
// wherever its reader does.
void resolve_bindings(const SkillFileSchema& schema, SkillFileContext& c, SkillDefinition& def);

// Pass 5 (on a definition without errors).
void trial_build(const SkillDefinition& def, const ParamPlaces& places, Diagnostics& d);

// The `sensing:` section's stages, in chain order: each is the primitive type of its name.
extern const std::vector<std::string> kSensingStages;
// The primitive types a file may declare among its `primitives:` (not the sensing stages).
std::vector<std::string> user_primitive_types();
// "primitive 'edge' (guarded_move)", "sensing 'tare'": how messages name a resolved instance.
std::string instance_what(const InstanceDef& inst);
// The names of the user's instances (what `run:`, `on:` and bindings may name), for hints.
std::vector<std::string> user_instance_names(const SkillDefinition& def);
// The index of the user's instance called `name`, if there is one.
std::optional<std::size_t> find_user_instance(const SkillDefinition& def, const std::string& name);

}  // namespace smp::skill
