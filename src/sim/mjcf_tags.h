#pragma once
// The tags of an MJCF text, with where each stands: enough of XML to find what a model names
// and where, not a validating parser (MuJoCo's own parser reports what is malformed). Setup only.
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace smp::sim {

struct MjcfTag {
  std::string name;                             // lower case as MuJoCo compares it
  bool closing = false;                         // </name>
  bool empty = false;                           // <name ... />: no children, no end tag
  std::size_t offset = 0;                       // bytes from the text's start to its '<'
  std::map<std::string, std::string> values;    // attribute values, quotes removed
  std::map<std::string, std::size_t> value_at;  // bytes from the text's start to each value
};

// The start and end tags of an XML text in order (comments, CDATA and declarations skipped).
std::vector<MjcfTag> mjcf_tags(std::string_view xml);

// "LINE:COLUMN" (both from 1; the column counts bytes) of `offset` in `text`.
std::string mjcf_line_column(std::string_view text, std::size_t offset);

}  // namespace smp::sim
