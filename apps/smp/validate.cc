#include "validate.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "cli_support.h"
#include "smp/config/yaml_text.h"
#include "smp/montecarlo/sweep_file.h"
#include "smp/montecarlo/trial_runner.h"
#include "smp/montecarlo/tune_file.h"
#include "smp/sim/world_file.h"
#include "smp/skill/overrides.h"

namespace smp::cli {
namespace {

enum class FileKind { kSkill, kWorld, kSweep, kTune };

// What a file is, by its top-level keys: a sweep file names its `sweep:`, a tune file its
// `tune:`, a world file its `world:` (and has no states); anything else is read as a skill file,
// whose errors then say what a skill file needs.
FileKind kind_of(const std::string& path) {
  Diagnostics ignored;
  const auto text = config::read_config_file(path, ignored, "a file");
  if (!text) return FileKind::kSkill;
  try {
    const YAML::Node root = YAML::Load(*text);
    if (!root.IsMap()) return FileKind::kSkill;
    if (root["sweep"]) return FileKind::kSweep;
    if (root["tune"]) return FileKind::kTune;
    if (root["world"] && !root["states"]) return FileKind::kWorld;
  } catch (const YAML::Exception&) {
  }
  return FileKind::kSkill;
}

// A sweep's trial 0 loaded with its drawn values, as the sweep would run it: a swept key the
// skill or the world does not have, or a value they refuse, is an error at the key's line here
// and not only once the sweep runs. Prints the error; true if the trial loads.
bool first_trial_loads(const montecarlo::SweepDefinition& sweep) {
  if (sweep.total_trials() == 0) return true;
  const montecarlo::TrialLoad load = montecarlo::load_trial(sweep, 0);
  if (load.error) {
    Diagnostics d;
    d.error(load.error->where, load.error->message);
    print_diagnostics(d);
  }
  return load.trial.has_value();
}

// Loads one file of its kind, prints its messages and one line if it is valid; true if valid.
bool validate_one(const std::string& file, const skill::SplitOverrides& sets) {
  switch (kind_of(file)) {
    case FileKind::kWorld: {
      const sim::WorldLoad w = sim::load_world_file(file, sets.world);
      print_diagnostics(w.diagnostics);
      if (w.world) fmt::print("{}: ok (world '{}')\n", file, w.name);
      return w.world.has_value();
    }
    case FileKind::kSweep: {
      const montecarlo::SweepLoad s = montecarlo::load_sweep_file(file);
      print_diagnostics(s.diagnostics);
      if (!s.sweep || !first_trial_loads(*s.sweep)) return false;
      fmt::print("{}: ok (sweep '{}': {} trials)\n", file, s.sweep->name, s.sweep->total_trials());
      return true;
    }
    case FileKind::kTune: {
      const montecarlo::TuneLoad t = montecarlo::load_tune_file(file);
      print_diagnostics(t.diagnostics);
      if (t.tune && !first_trial_loads(t.tune->training)) return false;
      if (t.tune)
        fmt::print("{}: ok (tune '{}': {} parameters of {}, {} training trials)\n", file,
                   t.tune->name, t.tune->search.size(), t.tune->skill,
                   t.tune->training.total_trials());
      return t.tune.has_value();
    }
    case FileKind::kSkill: break;
  }
  const skill::SkillLoad r = skill::load_skill_file(file, sets.skill);
  print_diagnostics(r.diagnostics);
  if (r.skill) {
    // What the file wrote, and apart from it what the loader made: the states' timeouts and
    // distances, the sensing chain's stages.
    std::size_t written = 0, hidden = 0, sensing = 0, finals = 0;
    for (const skill::InstanceDef& i : r.skill->instances)
      ++(i.role == skill::InstanceRole::kPrimitive ? written
         : i.role == skill::InstanceRole::kHidden  ? hidden
                                                   : sensing);
    for (const skill::StateDef& st : r.skill->states) finals += st.final;
    fmt::print("{}: ok ({}: {} primitives, {} states of which {} final; and {} state timeouts "
               "and distances{})\n",
               file, r.skill->name, written, r.skill->states.size(), finals, hidden,
               sensing ? fmt::format(", {} sensing stages", sensing) : "");
  }
  return r.skill.has_value();
}

}  // namespace

int validate(const std::vector<std::string>& files, const std::vector<std::string>& sets) {
  const auto overrides = parse_sets("validate", sets);
  if (!overrides) return 2;
  const skill::SplitOverrides split = skill::split_overrides(*overrides);
  int invalid = 0;
  for (const std::string& file : files) invalid += validate_one(file, split) ? 0 : 1;
  if (files.size() > 1) fmt::print("{} of {} files valid\n", files.size() - invalid, files.size());
  return invalid == 0 ? 0 : 2;
}

}  // namespace smp::cli
