#pragma once
// The skill's sensing chain, between the robot's raw force/torque reading and the primitives:
//   raw -> gravity_compensation -> tare -> low_pass -> Signals::wrench
// each stage optional (a skill file's `sensing:` section). Built once; step() is noexcept and
// allocation-free. Gravity comes first, so that the tare does not absorb a weight that moves
// with the tool's orientation; the stages after the tare restart when it completes.
#include <memory>
#include <vector>

#include "smp/skill/definition.h"

namespace smp::skill {

class SensingChain {
 public:
  explicit SensingChain(const SensingDef& def);  // @throw ParamError
  SensingChain(const SensingChain&) = delete;
  SensingChain& operator=(const SensingChain&) = delete;

  void reset(const Signals& bus) noexcept;
  // raw: the sensor's wrench (tool frame, about the tool point); bus: pose, twist, dt.
  const Wrench& step(const Wrench& raw, const Signals& bus) noexcept;
  const Wrench& output() const noexcept { return *out_; }
  // False while a tare is still averaging: the robot should be held still until then.
  bool ready() const noexcept;

 private:
  Wrench raw_;
  std::vector<std::unique_ptr<Primitive>> stages_;
  const Primitive* tare_ = nullptr;
  const Wrench* out_ = &raw_;
};

}  // namespace smp::skill
