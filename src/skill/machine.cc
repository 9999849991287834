#include "smp/skill/machine.h"

#include <cmath>
#include <functional>

#include "smp/skill/factory.h"

namespace smp::skill {

SkillMachine::SkillMachine(SkillDefinition def) : def_(std::move(def)) {
  if (def_.instances.size() > 64) throw std::invalid_argument("a skill may have at most 64 instances");
  bus_.dt = def_.control_period;
  // Readers after what they read (depth-first on bindings; the loader refuses cycles of types).
  std::vector<int> mark(def_.instances.size(), 0);
  std::function<void(std::size_t)> visit = [&](std::size_t i) {
    if (mark[i] == 2) return;
    if (mark[i] == 1) throw std::invalid_argument("binding cycle at instance " + def_.instances[i].name);
    mark[i] = 1;
    for (std::size_t b : def_.instances[i].bindings) visit(b);
    mark[i] = 2;
    order_.push_back(i);
  };
  for (std::size_t i = 0; i < def_.instances.size(); ++i) visit(i);

  instances_.resize(def_.instances.size());
  const Wrench unused;
  for (std::size_t i : order_) {
    std::vector<Primitive*> bound;
    for (std::size_t b : def_.instances[i].bindings) bound.push_back(instances_[b].get());
    instances_[i] = build_primitive(def_.instances[i], bound, bus_, unused);
    const Mask bit = Mask{1} << i;
    const PrimitiveInfo& info = *def_.instances[i].info;
    if (info.sink == ActionSink::kReference) reference_mask_ |= bit;
    if (info.sink == ActionSink::kCommand) command_mask_ |= bit;
  }
  for (const StateDef& s : def_.states) {
    Mask m = 0;
    for (std::size_t i : s.run) m |= Mask{1} << i;
    state_masks_.push_back(m);
    std::vector<Transition> ts;
    for (const TransitionDef& t : s.transitions) ts.push_back({t.instance, t.event, t.target});
    transitions_.push_back(std::move(ts));
  }
  bumpless_decay_ = def_.bumpless_time > 0 ? std::exp(-def_.control_period / def_.bumpless_time) : 0.0;
  records_.reserve(kTransitionCapacity);
  raised_.resize(instances_.size());
}

void SkillMachine::start() noexcept {
  active_ = 0;
  last_stepped_ = 0;
  v_cmd_ = v_ref_ = reference_terms_ = bumpless_ = Twist::Zero();
  records_.clear();
  dropped_ = 0;
  clear_raised();
  enter(def_.initial);
}

void SkillMachine::enter(std::size_t state) noexcept {
  state_ = state;
  const Mask next = state_masks_[state];
  const Mask entering = next & ~active_;
  for (std::size_t i : order_) {
    if (entering & (Mask{1} << i)) instances_[i]->reset(bus_);
  }
  active_ = next;
}

void SkillMachine::step_mask(Mask m) noexcept {
  for (std::size_t i : order_) {
    const Mask bit = Mask{1} << i;
    if (!(m & bit)) continue;
    instances_[i]->step(bus_);
    const EventSet events = instances_[i]->output().events;
    if (!events.empty()) {
      raised_[i].insert_all(events);
      raised_mask_ |= bit;
    }
  }
  last_stepped_ = m;
}

void SkillMachine::clear_raised() noexcept {
  for (Mask m = raised_mask_; m != 0; m &= m - 1) raised_[static_cast<std::size_t>(__builtin_ctzll(m))].clear();
  raised_mask_ = 0;
}

void SkillMachine::step() noexcept {
  clear_raised();
  if (finished()) {
    v_cmd_ = v_ref_ = Twist::Zero();
    bus_.v_cmd_prev = bus_.v_ref_prev = Twist::Zero();
    return;
  }
  const Mask stepped_before = last_stepped_;
  for (int pass = 0; pass < def_.max_transitions_per_cycle; ++pass) {
    step_mask(active_);
    const Transition* fired = nullptr;
    for (const Transition& t : transitions_[state_]) {
      if (instances_[t.instance]->output().events.contains(t.event)) {
        fired = &t;
        break;
      }
    }
    if (fired == nullptr) break;
    if (records_.size() < kTransitionCapacity) {
      records_.push_back({bus_.t, static_cast<std::uint16_t>(state_), static_cast<std::uint16_t>(fired->target),
                          static_cast<std::uint16_t>(fired->instance), fired->event});
    } else {
      ++dropped_;
    }
    enter(fired->target);
    if (finished()) break;
  }
  if (finished()) {  // stop at once: no motion is commanded from a final state
    v_cmd_ = v_ref_ = Twist::Zero();
    bus_.v_cmd_prev = bus_.v_ref_prev = Twist::Zero();
    return;
  }

  Twist command, reference;
  for (std::size_t i = 0; i < instances_.size(); ++i) {
    const Mask bit = Mask{1} << i;
    if (!(last_stepped_ & bit)) continue;
    if (command_mask_ & bit) command += instances_[i]->output().twist;
    if (reference_mask_ & bit) reference += instances_[i]->output().twist;
  }
  // Bumpless transfer: when the set of accommodation terms changes, carry the difference over
  // and let it decay, so that v_ref does not jump with the switch.
  if ((last_stepped_ & reference_mask_) != (stepped_before & reference_mask_) && stepped_before != 0) {
    bumpless_ = (reference_terms_ + bumpless_) - reference;
  } else {
    bumpless_ = bumpless_decay_ * bumpless_;
  }
  reference_terms_ = reference;
  v_cmd_ = command;
  v_ref_ = command + reference + bumpless_;
  bus_.v_cmd_prev = v_cmd_;
  bus_.v_ref_prev = v_ref_;
}

std::vector<std::pair<std::string, const double*>> SkillMachine::sensing_outputs() const {
  std::vector<std::pair<std::string, const double*>> out;
  for (std::size_t i = 0; i < def_.instances.size(); ++i) {
    const auto& outputs = def_.instances[i].info->sensing_outputs;
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      out.emplace_back(def_.instances[i].name + "." + std::string(outputs[k].name),
                       &instances_[i]->output().sensing[k]);
    }
  }
  return out;
}

const double* SkillMachine::sensing_output(std::string_view name) const {
  for (const auto& [n, p] : sensing_outputs()) {
    if (n == name) return p;
  }
  return nullptr;
}

}  // namespace smp::skill
