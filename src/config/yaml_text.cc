#include "smp/config/yaml_text.h"

#include "smp/files/read_file.h"

#include <fmt/format.h>

#include <vector>

namespace smp::config {
namespace {

struct Position {
  int line = 1, column = 1;
};

// The place of the first byte that is not valid UTF-8, if any.
std::optional<Position> invalid_utf8(std::string_view s) {
  Position p;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) n = 1, cp = c;
    else if ((c & 0xE0) == 0xC0) n = 2, cp = c & 0x1F;
    else if ((c & 0xF0) == 0xE0) n = 3, cp = c & 0x0F;
    else if ((c & 0xF8) == 0xF0) n = 4, cp = c & 0x07;
    else return p;
    if (i + n > s.size()) return p;
    for (std::size_t k = 1; k < n; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return p;
      cp = (cp << 6) | (cc & 0x3F);
    }
    const bool overlong = (n == 2 && cp < 0x80) || (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
    if (overlong || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return p;
    if (c == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
    i += n;
  }
  return std::nullopt;
}

// A conservative estimate of the nesting depth: indentation levels plus sequence dashes plus
// open flow brackets, outside quotes and comments. Returns the place where it first passes max.
std::optional<Position> too_deep(std::string_view s, int max) {
  std::vector<int> indents;
  int flow = 0;
  Position p;
  std::size_t i = 0;
  while (i < s.size()) {
    // Start of a line: its indentation and leading "- " markers.
    int indent = 0;
    while (i < s.size() && s[i] == ' ') ++indent, ++i;
    const bool blank = i >= s.size() || s[i] == '\n' || s[i] == '#' || s[i] == '\r';
    int dashes = 0;
    if (!blank && flow == 0) {
      while (!indents.empty() && indents.back() >= indent) indents.pop_back();
      indents.push_back(indent);
      std::size_t j = i;
      while (j + 1 < s.size() && s[j] == '-' && (s[j + 1] == ' ' || s[j + 1] == '\n')) {
        ++dashes;
        j += 2;
        while (j < s.size() && s[j] == ' ') ++j;
      }
    }
    if (static_cast<int>(indents.size()) + dashes + flow > max) return Position{p.line, indent + 1};
    // The rest of the line: flow brackets outside quotes and comments.
    char quote = 0;
    int column = indent + 1;
    for (; i < s.size() && s[i] != '\n'; ++i, ++column) {
      const char c = s[i];
      if (quote != 0) {
        if (c == quote) quote = 0;
        else if (c == '\\' && quote == '"') ++i, ++column;
        continue;
      }
      if (c == '#' && (column == 1 || s[i - 1] == ' ')) {
        while (i < s.size() && s[i] != '\n') ++i;
        break;
      }
      if (c == '"' || c == '\'') quote = c;
      else if (c == '[' || c == '{') {
        if (static_cast<int>(indents.size()) + dashes + ++flow > max) return Position{p.line, column};
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
    }
    ++i;  // past '\n'
    ++p.line;
  }
  return std::nullopt;
}

}  // namespace

Location at(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

std::optional<YAML::Node> parse_yaml(std::string_view text, const std::string& file, Diagnostics& d,
                                     std::string_view what) {
  if (text.size() > kMaxFileBytes) {
    d.error({file, 0, 0}, fmt::format("file is {} bytes; {} may be at most {} bytes (1 MiB)",
                                      text.size(), what, kMaxFileBytes));
    return std::nullopt;
  }
  if (auto p = invalid_utf8(text)) {
    d.error({file, p->line, p->column}, fmt::format("invalid UTF-8: {} must be UTF-8 text", what));
    return std::nullopt;
  }
  if (text.find('\0') != std::string_view::npos) {
    d.error({file, 0, 0}, fmt::format("file contains a NUL byte: {} must be text", what));
    return std::nullopt;
  }
  if (auto p = too_deep(text, kMaxNesting)) {
    d.error({file, p->line, p->column}, fmt::format("nesting deeper than {} levels", kMaxNesting));
    return std::nullopt;
  }
  try {
    YAML::Node root = YAML::Load(std::string(text));
    return root;
  } catch (const YAML::Exception& e) {
    d.error({file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg);
  } catch (const std::exception& e) {
    d.error({file, 0, 0}, std::string("YAML: ") + e.what());
  }
  return std::nullopt;
}

std::optional<std::string> read_config_file(const std::string& path, Diagnostics& d,
                                            std::string_view what, files::FileSnapshot* snapshot) {
  try {
    if (snapshot != nullptr) return snapshot->text(path, kMaxFileBytes, what);
    return files::read_regular_file(path, kMaxFileBytes, what);
  } catch (const files::ReadError& e) {
    std::string_view message(e.what());  // "PATH: reason": the path goes in the location
    if (message.starts_with(path + ": ")) message.remove_prefix(path.size() + 2);
    d.error({path, 0, 0}, std::string(message));
    return std::nullopt;
  }
}

}  // namespace smp::config
