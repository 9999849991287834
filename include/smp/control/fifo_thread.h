#pragma once
// A thread of the real-time path at SCHED_FIFO after it started (std::thread has no attributes):
// the driver's state thread, the emulated controller's cycle and senders. Beside other work on
// the same cores they then preempt it instead of waiting their turn.
#include <string>
#include <string_view>
#include <thread>

namespace smp {

// Moves `thread` to SCHED_FIFO at `priority` (1-99); 0 leaves it as it is. Returns 0, or the
// error of the refusal (EPERM without CAP_SYS_NICE), the thread then staying at normal priority.
// No allocation.
int run_at_fifo(std::thread& thread, int priority) noexcept;

// The warning for SCHED_FIFO `priority` refused with `error`: what runs at normal priority and
// what that risks (`consequence`), and how to grant it. Setup code (allocates).
std::string fifo_refused_text(int priority, int error, std::string_view consequence);

}  // namespace smp
