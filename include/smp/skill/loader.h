#pragma once
// Skill files (YAML, see docs/skill-files.md) to a validated SkillDefinition. Everything that can
// be wrong in a file is found here, before the first cycle, and reported as
// "FILE:LINE:COLUMN: error: ..." with the choices or the closest names; all errors, not only the
// first. Never throws for a bad file.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "smp/files/file_snapshot.h"
#include "smp/skill/definition.h"

namespace smp::skill {

// A command-line override of a skill parameter: --set name=value (value in YAML syntax).
struct Override {
  std::string name;
  std::string value;
};
// Parses "name=value"; nothing if there is no '='.
std::optional<Override> parse_override(std::string_view text);

struct SkillLoad {
  std::optional<SkillDefinition> skill;  // set when there was no error
  Diagnostics diagnostics;               // errors and warnings, in the order found
};

// `file` names the text in messages.
SkillLoad load_skill_text(std::string_view text, const std::string& file,
                           const std::vector<Override>& overrides = {});
// Reads the file first (an unreadable file is an error like any other); from the snapshot's
// text when one is given (files/file_snapshot.h).
SkillLoad load_skill_file(const std::string& path, const std::vector<Override>& overrides = {},
                          files::FileSnapshot* snapshot = nullptr);

}  // namespace smp::skill
