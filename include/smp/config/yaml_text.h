#pragma once
// Reading a YAML configuration text safely (skill and world files; setup only): the limits a
// file must meet before yaml-cpp sees it
// (size, UTF-8, nesting), the parse with its errors turned into diagnostics, node locations.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <string_view>

#include "smp/diagnostics/diagnostics.h"
#include "smp/files/file_snapshot.h"

namespace smp::config {

inline constexpr std::size_t kMaxFileBytes = 1 << 20;  // 1 MiB
inline constexpr int kMaxNesting = 64;

// Parses `text`; on any problem reports it (with its place) and returns nothing. `what` names
// the kind of file in messages: "a skill file", "a world file", "a sweep file".
std::optional<YAML::Node> parse_yaml(std::string_view text, const std::string& file, Diagnostics& d,
                                     std::string_view what = "a skill file");

// A configuration file's text: only a regular file (a folder or a device is refused before a
// byte is read) of at most kMaxFileBytes; nothing, and the reason at `path` ("is a directory,
// not a world file", "10500575 bytes, more than the 1048576 bytes a skill file may have",
// "cannot read it (No such file or directory)"), when it cannot be read. With a snapshot, the
// text it keeps for that path (read into it the first time: files/file_snapshot.h).
std::optional<std::string> read_config_file(const std::string& path, Diagnostics& d,
                                            std::string_view what = "a skill file",
                                            files::FileSnapshot* snapshot = nullptr);

// Where a node starts, 1-based.
Location at(const std::string& file, const YAML::Node& node);

}  // namespace smp::config
