#include "smp/config/field_reader.h"

#include <fmt/format.h>

#include <utility>

namespace smp::config {

void FieldSources::override_with(const std::string& dotted, ValueReader& reader) {
  overrides_[dotted] = &reader;
}

ValueReader* FieldSources::override_of(const std::string& dotted) const {
  const auto it = overrides_.find(dotted);
  return it != overrides_.end() ? it->second : nullptr;
}

Location FieldSources::where(const std::string& dotted, const Location& fallback) const {
  if (const auto it = places_.find(dotted); it != places_.end()) return it->second;
  const std::string section = dotted.substr(0, dotted.find('.') + 1);
  const Location* first = nullptr;  // in file order
  for (const auto& [name, place] : places_) {
    if (name.starts_with(section) &&
        (first == nullptr ||
         std::pair(place.line, place.column) < std::pair(first->line, first->column)))
      first = &place;
  }
  return first != nullptr ? *first : fallback;
}

std::string field_name(const FieldReadOptions& o, std::string_view name) {
  if (o.naming == FieldNaming::kQuoted) return fmt::format("{}: '{}'", o.prefix, name);
  return dotted(o.prefix, name);
}

}  // namespace smp::config
