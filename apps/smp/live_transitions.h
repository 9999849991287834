#pragma once
// The states of a run on the real-time runner, printed as they happen, off the cycle's thread.
// The cycle's thread only publishes how far the skill has got (atomic stores: no lock, no
// allocation, no I/O); a printer thread polls every 20 ms and prints the new transitions. A
// transition record is never moved or changed once written (SkillMachine::transitions()), so
// the printer reads the ones published without a lock.
#include <atomic>
#include <cstddef>
#include <thread>

#include "smp/control/cycle.h"
#include "smp/skill/machine.h"

namespace smp::cli {

class LiveTransitions {
 public:
  explicit LiveTransitions(const SkillMachine& skill);
  ~LiveTransitions();  // finish()es
  LiveTransitions(const LiveTransitions&) = delete;
  LiveTransitions& operator=(const LiveTransitions&) = delete;

  // Cycle thread, after each cycle: noexcept, allocation-free.
  void publish(const ControlCycle& c) noexcept;
  // Calling thread: stops the printer and prints what it had not printed yet.
  void finish();

 private:
  void print_new();

  const SkillMachine& skill_;
  const TransitionRecord* records_;  // the machine's, reserved at its construction
  std::atomic<bool> started_{false};
  std::atomic<double> tare_{0.0};        // s, the tare before the skill's start
  std::atomic<std::size_t> count_{0};    // transitions written so far
  std::atomic<bool> done_{false};
  bool announced_ = false;               // printer thread only, then finish()
  std::size_t printed_ = 0;              // ...
  std::thread printer_;
};

}  // namespace smp::cli
