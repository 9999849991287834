#include "mjcf_tags.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace smp::sim {
namespace {

std::string lower_ascii(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::vector<MjcfTag> mjcf_tags(std::string_view x) {
  std::vector<MjcfTag> tags;
  std::size_t i = 0;
  const auto skip_to = [&](std::string_view end) {
    const std::size_t at = x.find(end, i);
    i = at == std::string_view::npos ? x.size() : at + end.size();
  };
  while ((i = x.find('<', i)) != std::string_view::npos) {
    if (x.substr(i, 4) == "<!--") {
      skip_to("-->");
      continue;
    }
    if (x.substr(i, 9) == "<![CDATA[") {
      skip_to("]]>");
      continue;
    }
    if (i + 1 < x.size() && (x[i + 1] == '?' || x[i + 1] == '!')) {
      skip_to(">");
      continue;
    }
    MjcfTag t;
    t.offset = i;
    ++i;
    if (i < x.size() && x[i] == '/') {
      t.closing = true;
      ++i;
    }
    const std::size_t name_end = std::min(x.find_first_of(" \t\r\n/>", i), x.size());
    t.name = lower_ascii(std::string(x.substr(i, name_end - i)));
    i = name_end;
    while (i < x.size() && x[i] != '>') {
      const std::size_t key = x.find_first_not_of(" \t\r\n", i);
      if (key == std::string_view::npos) {
        i = x.size();
        break;
      }
      if (x[key] == '/' || x[key] == '>') {
        t.empty = x[key] == '/';
        i = x[key] == '/' ? key + 1 : key;
        continue;
      }
      const std::size_t eq = x.find_first_of("=>", key);
      if (eq == std::string_view::npos || x[eq] == '>') {
        i = eq;
        break;
      }
      const std::size_t quote = x.find_first_of("\"'", eq);
      if (quote == std::string_view::npos) {
        i = x.size();
        break;
      }
      const std::size_t close = x.find(x[quote], quote + 1);
      if (close == std::string_view::npos) {
        i = x.size();
        break;
      }
      std::string k(x.substr(key, eq - key));
      while (!k.empty() && std::isspace(static_cast<unsigned char>(k.back()))) k.pop_back();
      k = lower_ascii(k);
      t.values[k] = std::string(x.substr(quote + 1, close - quote - 1));
      t.value_at[k] = quote + 1;
      t.empty = false;  // a '/' before an attribute ends nothing
      i = close + 1;
    }
    tags.push_back(std::move(t));
  }
  return tags;
}

std::string mjcf_line_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  const std::size_t line =
      1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t last = before.rfind('\n');
  const std::size_t column = last == std::string_view::npos ? offset + 1 : offset - last;
  return fmt::format("{}:{}", line, column);
}

}  // namespace smp::sim
