#include "smp/skill/sensing_chain.h"

#include "smp/primitives/tare.h"
#include "smp/skill/factory.h"

namespace smp::skill {

SensingChain::SensingChain(const SensingDef& def) {
  const Signals unused_bus;
  auto add = [&](const InstanceDef& stage) {
    stages_.push_back(build_primitive(stage, {}, unused_bus, *out_));
    out_ = &stages_.back()->output().wrench;
  };
  if (def.gravity) add(def.gravity_compensation);
  if (def.tare) {
    add(def.tare_def);
    tare_ = stages_.back().get();
  }
  if (def.low_pass) add(def.low_pass_def);
}

void SensingChain::reset(const Signals& bus) noexcept {
  for (auto& s : stages_) s->reset(bus);
}

const Wrench& SensingChain::step(const Wrench& raw, const Signals& bus) noexcept {
  raw_ = raw;
  const bool was_ready = ready();
  bool restart = false;
  for (auto& s : stages_) {
    // The stages after a tare start afresh when it completes: a filter still holding the bias
    // would otherwise read as a force that fades.
    if (restart) s->reset(bus);
    s->step(bus);
    if (s.get() == tare_ && !was_ready && ready()) restart = true;
  }
  return *out_;
}

bool SensingChain::ready() const noexcept { return tare_ == nullptr || tare_->output().sensing[Tare::kTared] == 1.0; }

}  // namespace smp::skill
