#pragma once
// A skill's states printed as they happen, off the cycle's thread (`smp run`). The
// cycle's thread only publishes how far the skill has got (atomic stores: no lock, no
// allocation, no I/O); a printer thread polls every 20 ms and prints the new transitions. A
// transition record is never moved or changed once written (SkillMachine::transitions()), so
// the printer reads the ones published without a lock. The lines are `smp run`'s:
//       0.000 s  start in 'find_edge' (sensor tared for 0.221 s)
//       0.585 s  find_edge -> lift_clear on edge.contact
#include <atomic>
#include <cstddef>
#include <cstdio>
#include <string>
#include <thread>

#include "smp/control/cycle.h"
#include "smp/skill/machine.h"

namespace smp::report {

// The lines, each with its newline: the skill's start after the tare (s), and a transition.
std::string start_line(const skill::SkillDefinition& skill, double tare_time);
std::string transition_line(const skill::SkillDefinition& skill, const skill::TransitionRecord& t);

class LiveTransitions {
 public:
  // Starts the printer thread, which writes to `out`. Setup: @throw std::system_error.
  explicit LiveTransitions(const skill::SkillMachine& skill, std::FILE* out = stdout);
  ~LiveTransitions();  // finish()es
  LiveTransitions(const LiveTransitions&) = delete;
  LiveTransitions& operator=(const LiveTransitions&) = delete;

  // Cycle thread, after each cycle: noexcept, allocation-free.
  void publish(const ControlCycle& c) noexcept;
  // Calling thread: stops the printer and prints what it had not printed yet.
  void finish();

 private:
  void print_new();

  const skill::SkillMachine& skill_;
  std::FILE* out_;
  const skill::TransitionRecord* records_;  // the machine's, reserved at its construction
  std::atomic<bool> started_{false};
  double tare_ = 0.0;                    // s, the tare: written once, before started_
  std::atomic<std::size_t> count_{0};    // transitions written so far
  std::atomic<bool> done_{false};
  bool announced_ = false;               // printer thread only, then finish()
  std::size_t printed_ = 0;              // ...
  std::thread printer_;
};

}  // namespace smp::report
