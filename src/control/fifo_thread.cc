#include "smp/control/fifo_thread.h"

#include <pthread.h>
#include <sched.h>

namespace smp {

int run_at_fifo(std::thread& thread, int priority) noexcept {
  if (priority <= 0) return 0;
  sched_param param{};
  param.sched_priority = priority;
  return pthread_setschedparam(thread.native_handle(), SCHED_FIFO, &param);
}

}  // namespace smp
