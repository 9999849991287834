#include "live_transitions.h"

#include <fmt/format.h>

#include <chrono>

#include "smp/primitives/event.h"

namespace smp::cli {

LiveTransitions::LiveTransitions(const SkillMachine& skill)
    : skill_(skill), records_(skill.transitions().data()) {
  printer_ = std::thread([this] {
    while (!done_.load(std::memory_order_acquire)) {
      print_new();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
}

LiveTransitions::~LiveTransitions() { finish(); }

void LiveTransitions::publish(const ControlCycle& c) noexcept {
  if (!c.skill_started()) return;
  if (!started_.load(std::memory_order_relaxed)) {
    tare_.store(c.skill_start_time(), std::memory_order_relaxed);
    started_.store(true, std::memory_order_release);
  }
  count_.store(skill_.transitions().size(), std::memory_order_release);
}

void LiveTransitions::finish() {
  if (!printer_.joinable()) return;
  done_.store(true, std::memory_order_release);
  printer_.join();
  print_new();
}

void LiveTransitions::print_new() {
  if (!started_.load(std::memory_order_acquire)) return;
  const SkillDefinition& d = skill_.definition();
  if (!announced_) {
    fmt::print("  {:8.3f} s  start in '{}' (sensor tared for {:.3f} s)\n", 0.0,
               d.states[d.initial].name, tare_.load(std::memory_order_relaxed));
    announced_ = true;
  }
  const std::size_t n = count_.load(std::memory_order_acquire);
  for (; printed_ < n; ++printed_) {
    const TransitionRecord& t = records_[printed_];
    fmt::print("  {:8.3f} s  {} -> {} on {}.{}\n", t.t, d.states[t.from].name, d.states[t.to].name,
               d.instances[t.instance].name, event_name(t.event));
  }
  std::fflush(stdout);
}

}  // namespace smp::cli
