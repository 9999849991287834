#include "smp/primitives/catalog.h"

#include <array>

#include "smp/primitives/registry.h"

namespace smp {
namespace {

template <class... T>
std::array<const PrimitiveInfo*, sizeof...(T)> describe_all(TypeList<T...>) {
  return {&T::describe()...};
}

}  // namespace

std::span<const PrimitiveInfo* const> primitive_catalog() {
  static const auto all = describe_all(AllPrimitives{});
  return all;
}

const PrimitiveInfo* find_primitive(std::string_view type) {
  for (const PrimitiveInfo* info : primitive_catalog()) {
    if (info->type == type) return info;
  }
  return nullptr;
}

}  // namespace smp
