#pragma once
// The two files of a run in the simulated cell, read the way `smp run`, `smp sweep` (once per
// trial) and the tools built on the library all read them: the skill file with its skill
// overrides, then, when it loads, the world file (given, else the skill's default world) with
// the world fields' overrides. Setup only; nothing throws for a bad file.
#include <optional>
#include <string>

#include "smp/sim/world_file.h"
#include "smp/skill/loader.h"
#include "smp/skill/overrides.h"

namespace smp::sim {

// worlds/<skill name>.yaml beside the skill file's skills/ folder.
std::string default_world_path(const std::string& skill_path, const std::string& skill_name);

struct RunFiles {
  skill::SkillLoad skill;          // its diagnostics, and the skill when it loaded
  std::string world_path;          // the world file read (empty when the skill did not load)
  std::optional<WorldLoad> world;  // read only when the skill loaded
  bool ok() const noexcept { return skill.skill && world && world->world; }
};

// world_path empty: the skill's default world. Both texts from the snapshot when one is given
// (a sweep's: files/file_snapshot.h).
RunFiles load_run_files(const std::string& skill_path, const std::string& world_path,
                        const skill::SplitOverrides& overrides,
                        files::FileSnapshot* snapshot = nullptr);

}  // namespace smp::sim
