#pragma once
// The runtime of a loaded skill: its primitive instances built and wired once, and a per-cycle
// step that is allocation-free, deterministic and string-free.
//   1. every instance active in the current state steps, readers after the instances they read;
//   2. the state's transitions are scanned in declaration order: the first whose event was
//      raised fires (at most max_transitions_per_cycle per cycle; after a transition the new
//      state's instances step in the same cycle before the next scan);
//   3. v_cmd = sum of the command outputs of the instances that stepped last, v_ref = v_cmd +
//      sum of their reference outputs (accommodation) + a bumpless-transfer term that keeps v_ref
//      continuous when the accommodation changes between states and decays with bumpless_time.
// An instance active in two consecutive states keeps its inner state; one that becomes active
// is reset on entry. In a final state both velocities are zero.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "smp/skill/definition.h"

namespace smp::skill {

struct TransitionRecord {
  double t = 0.0;                // s, bus time of the cycle it fired in
  std::uint16_t from = 0, to = 0;  // state indices
  std::uint16_t instance = 0;    // whose event
  Event event = Event::kContact;
};

class SkillMachine {
 public:
  static constexpr std::size_t kTransitionCapacity = 4096;

  // Builds every instance (setup: may allocate and throw ParamError).
  explicit SkillMachine(SkillDefinition def);
  SkillMachine(const SkillMachine&) = delete;
  SkillMachine& operator=(const SkillMachine&) = delete;

  // The bus the primitives read: the caller writes sensing (t, cycle, pose, twist, conditioned
  // wrench) before each step; the machine writes v_cmd_prev and v_ref_prev after it.
  Signals& bus() noexcept { return bus_; }
  const Signals& bus() const noexcept { return bus_; }

  void start() noexcept;  // enters the initial state at the bus's time
  void step() noexcept;

  const Twist& commanded() const noexcept { return v_cmd_; }  // v_cmd, tool frame
  const Twist& reference() const noexcept { return v_ref_; }  // v_ref, tool frame

  std::size_t state() const noexcept { return state_; }
  bool finished() const noexcept { return def_.states[state_].final; }
  bool succeeded() const noexcept { return finished() && def_.states[state_].success; }
  // Since start(), in order. The storage is reserved at construction (kTransitionCapacity) and
  // a record is never moved or changed once written, so another thread may read the first n
  // records once the stepping thread has published n (report/live_transitions.h).
  std::span<const TransitionRecord> transitions() const noexcept { return records_; }
  // The events instance i raised in the last step() (every pass of it, so an event that fired a
  // transition is there too); empty for an instance that did not step. raised_instances() has
  // bit i set when instance i raised any.
  EventSet raised(std::size_t i) const noexcept { return raised_[i]; }
  std::uint64_t raised_instances() const noexcept { return raised_mask_; }
  std::size_t transitions_dropped() const noexcept { return dropped_; }  // past the capacity

  const SkillDefinition& definition() const noexcept { return def_; }
  const Primitive& instance(std::size_t i) const { return *instances_.at(i); }
  // Setup: every sensing output as ("INSTANCE.OUTPUT", pointer to its value), declaration order.
  std::vector<std::pair<std::string, const double*>> sensing_outputs() const;
  // Setup: one sensing output by "INSTANCE.OUTPUT"; nullptr if there is none.
  const double* sensing_output(std::string_view name) const;

 private:
  using Mask = std::uint64_t;  // one bit per instance (at most 64)
  struct Transition {
    std::size_t instance;
    Event event;
    std::size_t target;
  };
  void enter(std::size_t state) noexcept;
  void step_mask(Mask m) noexcept;
  void clear_raised() noexcept;

  SkillDefinition def_;
  Signals bus_;
  std::vector<std::unique_ptr<Primitive>> instances_;
  std::vector<std::size_t> order_;              // stepping order: read instances first
  std::vector<Mask> state_masks_;
  std::vector<std::vector<Transition>> transitions_;  // per state
  Mask reference_mask_ = 0;                     // instances whose output sums into v_ref
  Mask command_mask_ = 0;                       // instances whose output sums into v_cmd
  std::size_t state_ = 0;
  Mask active_ = 0;
  Mask last_stepped_ = 0;                       // instances that stepped last in the last cycle
  std::vector<EventSet> raised_;                // per instance: raised in the last step()
  Mask raised_mask_ = 0;                        // instances with a nonempty raised_
  Twist v_cmd_, v_ref_;
  Twist reference_terms_;                       // last cycle's sum of reference outputs
  Twist bumpless_;                              // decaying offset after an accommodation switch
  double bumpless_decay_ = 0.0;                 // per cycle
  std::vector<TransitionRecord> records_;       // reserved to kTransitionCapacity
  std::size_t dropped_ = 0;
};

}  // namespace smp::skill
