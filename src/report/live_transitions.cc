#include "smp/report/live_transitions.h"

#include <fmt/format.h>

#include <chrono>

#include "smp/primitives/event.h"

namespace smp::report {

std::string start_line(const skill::SkillDefinition& skill, double tare_time) {
  return fmt::format("  {:8.3f} s  start in '{}' (sensor tared for {:.3f} s)\n", 0.0,
                     skill.states[skill.initial].name, tare_time);
}

std::string transition_line(const skill::SkillDefinition& skill, const skill::TransitionRecord& t) {
  return fmt::format("  {:8.3f} s  {} -> {} on {}.{}\n", t.t, skill.states[t.from].name,
                     skill.states[t.to].name, skill.instances[t.instance].name, event_name(t.event));
}

LiveTransitions::LiveTransitions(const skill::SkillMachine& skill, std::FILE* out)
    : skill_(skill), out_(out), records_(skill.transitions().data()) {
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
    tare_ = c.skill_start_time();  // published by the release below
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
  const skill::SkillDefinition& d = skill_.definition();
  if (!announced_) {
    std::fputs(start_line(d, tare_).c_str(), out_);
    announced_ = true;
  }
  const std::size_t n = count_.load(std::memory_order_acquire);
  for (; printed_ < n; ++printed_) std::fputs(transition_line(d, records_[printed_]).c_str(), out_);
  std::fflush(out_);
}

}  // namespace smp::report
