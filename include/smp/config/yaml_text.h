#pragma once
// Reading a YAML configuration text safely (skill and world files; setup only): the limits a
// file must meet before yaml-cpp sees it
// (size, UTF-8, nesting), the parse with its errors turned into diagnostics, node locations.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <string_view>

#include "smp/skill/diagnostics.h"

namespace smp::config {

inline constexpr std::size_t kMaxFileBytes = 1 << 20;  // 1 MiB
inline constexpr int kMaxNesting = 64;

// Parses `text`; on any problem reports it (with its place) and returns nothing.
std::optional<YAML::Node> parse_yaml(std::string_view text, const std::string& file, Diagnostics& d);

// A configuration file's text, read up to just past kMaxFileBytes (parse_yaml reports a file
// that is too long); nothing, and "cannot open the file" at `path`, when it cannot be read.
std::optional<std::string> read_config_file(const std::string& path, Diagnostics& d);

// Where a node starts, 1-based.
Location at(const std::string& file, const YAML::Node& node);

}  // namespace smp::config
