#include "smp/sim/run_files.h"

#include <fmt/format.h>

#include <filesystem>
#include <system_error>

namespace smp::sim {

std::string default_world_path(const std::string& skill_path, const std::string& skill_name) {
  namespace fs = std::filesystem;
  return (fs::path(skill_path).parent_path().parent_path() / "worlds" / (skill_name + ".yaml"))
      .string();
}

RunFiles load_run_files(const std::string& skill_path, const std::string& world_path,
                        const skill::SplitOverrides& overrides, files::FileSnapshot* snapshot) {
  RunFiles files;
  files.skill = skill::load_skill_file(skill_path, overrides.skill, snapshot);
  if (!files.skill.skill) return files;
  files.world_path =
      world_path.empty() ? default_world_path(skill_path, files.skill.skill->name) : world_path;
  std::error_code error;
  const bool kept = snapshot != nullptr && snapshot->kept(files.world_path) != nullptr;
  if (world_path.empty() && !kept && !std::filesystem::exists(files.world_path, error)) {
    files.world.emplace();
    files.world->diagnostics.error(
        {skill_path, 0, 0},
        fmt::format("no world file given, and the skill's default world {} does not exist (the "
                    "default is worlds/<skill name>.yaml beside the skill file's folder, here "
                    "worlds/{}.yaml): name one with --world FILE, or `world:` in a sweep file",
                    files.world_path, files.skill.skill->name));
    return files;
  }
  files.world = load_world_file(files.world_path, overrides.world, snapshot);
  return files;
}

}  // namespace smp::sim
