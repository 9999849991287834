#include "smp/control/fifo_thread.h"

#include <fmt/format.h>
#include <pthread.h>
#include <sched.h>

#include <cstring>

namespace smp {

int run_at_fifo(std::thread& thread, int priority) noexcept {
  if (priority <= 0) return 0;
  sched_param param{};
  param.sched_priority = priority;
  return pthread_setschedparam(thread.native_handle(), SCHED_FIFO, &param);
}

std::string fifo_refused_text(int priority, int error, std::string_view consequence) {
  return fmt::format(
      "SCHED_FIFO priority {} refused ({}): {}; run as root, or grant CAP_SYS_NICE or an rtprio "
      "limit (/etc/security/limits.conf: '<user> - rtprio {}')",
      priority, std::strerror(error), consequence, priority);
}

}  // namespace smp
