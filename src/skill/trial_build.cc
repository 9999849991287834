// Pass 5: every instance and the sensing chain built once, as the machine will build them, so
// that a constructor's ParamError is reported at the parameter's place in the file.
#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "passes.h"
#include "smp/skill/factory.h"

namespace smp::skill {

void trial_build(const SkillDefinition& def, const ParamPlaces& places, Diagnostics& d) {
  Signals bus;
  bus.dt = def.control_period;
  const Wrench wrench_in;
  std::vector<std::unique_ptr<Primitive>> built(def.instances.size());
  auto build = [&](const InstanceDef& inst) {
    std::vector<Primitive*> bound;
    for (std::size_t b : inst.bindings) bound.push_back(built[b].get());
    try {
      return build_primitive(inst, bound, bus, wrench_in);
    } catch (const ParamError& e) {
      const auto place = places.find({inst.name, e.param()});
      d.error(place != places.end() ? place->second : inst.where,
              fmt::format("{}: '{}' {}", instance_what(inst), e.param(), e.detail()));
    }
    return std::unique_ptr<Primitive>();
  };
  // Instances without bindings first: only they can be bound (a binding names a dither).
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < def.instances.size(); ++i) {
      const std::vector<std::size_t>& bindings = def.instances[i].bindings;
      if (bindings.empty() == (pass == 1)) continue;
      if (std::any_of(bindings.begin(), bindings.end(),
                      [&](std::size_t b) { return built[b] == nullptr; })) {
        continue;  // its dither failed: already reported
      }
      built[i] = build(def.instances[i]);
    }
  }
  if (def.sensing.gravity) build(def.sensing.gravity_compensation);
  if (def.sensing.tare) build(def.sensing.tare_def);
  if (def.sensing.low_pass) build(def.sensing.low_pass_def);
}

}  // namespace smp::skill
