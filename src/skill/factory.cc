#include "smp/skill/factory.h"

#include <fmt/format.h>

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "smp/primitives/registry.h"

namespace smp::skill {
namespace {

// The type's Params with the file's values put in (index i of the definition = spec i).
template <class T>
typename T::Params fill(const InstanceDef& def) {
  typename T::Params p;
  const auto specs = T::param_specs();
  for (const auto& [index, value] : def.values) {
    if (index >= specs.size()) throw std::out_of_range("parameter index past the type's table");
    assign(def.info->type, specs[index], value, p);
  }
  return p;
}

// The registered type U whose instance T binds, by T's constructor T(Params, const U&, const
// Signals&); void when T has no such constructor.
template <class T, class List>
struct BoundType {
  using type = void;
};
template <class T, class U, class... Rest>
struct BoundType<T, TypeList<U, Rest...>> {
  using type = std::conditional_t<
      std::is_constructible_v<T, const typename T::Params&, const U&, const Signals&>, U,
      typename BoundType<T, TypeList<Rest...>>::type>;
};

// The port that reads another instance: the first with an instance_type.
std::string bound_port(const PrimitiveInfo& info) {
  for (const PortInfo& port : info.inputs) {
    if (!port.instance_type.empty()) return std::string(port.name);
  }
  return "command";
}

template <class U>
const U& bound_instance(const InstanceDef& def, std::span<Primitive* const> bound) {
  const auto* b = bound.empty() ? nullptr : dynamic_cast<const U*>(bound[0]);
  if (b == nullptr) {
    throw ParamError(std::string(def.info->type), bound_port(*def.info),
                     fmt::format("needs a {} instance", U::describe().type));
  }
  return *b;
}

// How T is built follows from its constructor: from its Params alone; from its Params and the
// wrench it conditions (a sensing-chain stage); or from its Params, the instance it binds and
// the bus.
template <class T>
std::unique_ptr<Primitive> build(const InstanceDef& def, std::span<Primitive* const> bound,
                                 const Signals& bus, const Wrench& wrench_in) {
  using P = typename T::Params;
  using Bound = typename BoundType<T, AllPrimitives>::type;
  if constexpr (std::is_constructible_v<T, const P&>) {
    return std::make_unique<T>(fill<T>(def));
  } else if constexpr (std::is_constructible_v<T, const P&, const Wrench&>) {
    return std::make_unique<T>(fill<T>(def), wrench_in);
  } else {
    static_assert(!std::is_void_v<Bound>,
                  "a primitive is built from (Params), (Params, const Wrench&) or (Params, const "
                  "Bound&, const Signals&) with Bound a registered type");
    return std::make_unique<T>(fill<T>(def), bound_instance<Bound>(def, bound), bus);
  }
}

struct Builder {
  std::string_view type;
  std::unique_ptr<Primitive> (*build)(const InstanceDef&, std::span<Primitive* const>,
                                      const Signals&, const Wrench&);
};

template <class... T>
std::array<Builder, sizeof...(T)> builders(TypeList<T...>) {
  return {Builder{T::describe().type, &build<T>}...};
}

}  // namespace

std::unique_ptr<Primitive> build_primitive(const InstanceDef& def, std::span<Primitive* const> bound,
                                           const Signals& bus, const Wrench& wrench_in) {
  static const auto all = builders(AllPrimitives{});
  for (const Builder& b : all) {
    if (b.type == def.info->type) return b.build(def, bound, bus, wrench_in);
  }
  throw ParamError(std::string(def.info->type), "type", "has no builder");
}

}  // namespace smp::skill
