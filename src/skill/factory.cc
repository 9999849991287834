#include "smp/skill/factory.h"

#include <functional>
#include <string>

#include "smp/primitives/accommodation.h"
#include "smp/primitives/correlation.h"
#include "smp/primitives/dither.h"
#include "smp/primitives/gravity_compensation.h"
#include "smp/primitives/guarded_move.h"
#include "smp/primitives/hole_centering.h"
#include "smp/primitives/orientation_hold.h"
#include "smp/primitives/low_pass.h"
#include "smp/primitives/spiral_search.h"
#include "smp/primitives/sweep.h"
#include "smp/primitives/tare.h"
#include "smp/primitives/threshold.h"
#include "smp/primitives/velocity.h"

namespace smp {
namespace {

// The type's Params with the file's values put in (index i of the definition = spec i).
template <class T>
typename T::Params fill(const InstanceDef& def) {
  typename T::Params p;
  const auto& specs = T::param_specs();
  for (const auto& [index, value] : def.values) assign(def.info->type, specs.at(index), value, p);
  return p;
}

const Dither& bound_dither(const InstanceDef& def, std::span<Primitive* const> bound) {
  const auto* d = bound.empty() ? nullptr : dynamic_cast<const Dither*>(bound[0]);
  if (d == nullptr) throw ParamError(std::string(def.info->type), "command", "needs a dither instance");
  return *d;
}

struct Entry {
  std::string_view type;
  std::function<std::unique_ptr<Primitive>(const InstanceDef&, std::span<Primitive* const>,
                                           const Signals&, const Wrench&)>
      build;
};

template <class T>
Entry plain(std::string_view type) {
  return {type, [](const InstanceDef& d, auto, const Signals&, const Wrench&) {
            return std::make_unique<T>(fill<T>(d));
          }};
}

template <class T>
Entry conditioning(std::string_view type) {
  return {type, [](const InstanceDef& d, auto, const Signals&, const Wrench& in) {
            return std::make_unique<T>(fill<T>(d), in);
          }};
}

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries{
      plain<Velocity>("velocity"),
      plain<Dither>("dither"),
      plain<GuardedMove>("guarded_move"),
      plain<Sweep>("sweep"),
      plain<Accommodation>("accommodation"),
      plain<OrientationHold>("orientation_hold"),
      plain<SpiralSearch>("spiral_search"),
      plain<ForceLimit>("force_limit"),
      plain<TorqueLimit>("torque_limit"),
      plain<DistanceLimit>("distance_limit"),
      plain<Timeout>("timeout"),
      conditioning<Tare>("tare"),
      conditioning<GravityCompensation>("gravity_compensation"),
      conditioning<LowPass>("low_pass"),
      {"correlation",
       [](const InstanceDef& d, std::span<Primitive* const> b, const Signals& bus, const Wrench&) {
         return std::make_unique<Correlation>(fill<Correlation>(d), bound_dither(d, b), bus);
       }},
      {"hole_centering",
       [](const InstanceDef& d, std::span<Primitive* const> b, const Signals& bus, const Wrench&) {
         return std::make_unique<HoleCentering>(fill<HoleCentering>(d), bound_dither(d, b), bus);
       }},
  };
  return entries;
}

}  // namespace

std::unique_ptr<Primitive> build_primitive(const InstanceDef& def, std::span<Primitive* const> bound,
                                           const Signals& bus, const Wrench& wrench_in) {
  for (const Entry& e : registry()) {
    if (e.type == def.info->type) return e.build(def, bound, bus, wrench_in);
  }
  throw ParamError(std::string(def.info->type), "type", "has no builder");
}

}  // namespace smp
