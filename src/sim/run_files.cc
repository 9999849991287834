#include "smp/sim/run_files.h"

#include <filesystem>

namespace smp::sim {

std::string default_world_path(const std::string& skill_path, const std::string& skill_name) {
  namespace fs = std::filesystem;
  return (fs::path(skill_path).parent_path().parent_path() / "worlds" / (skill_name + ".yaml"))
      .string();
}

RunFiles load_run_files(const std::string& skill_path, const std::string& world_path,
                        const SplitOverrides& overrides) {
  RunFiles files;
  files.skill = load_skill_file(skill_path, overrides.skill);
  if (!files.skill.skill) return files;
  files.world_path =
      world_path.empty() ? default_world_path(skill_path, files.skill.skill->name) : world_path;
  files.world = load_world_file(files.world_path, overrides.world);
  return files;
}

}  // namespace smp::sim
