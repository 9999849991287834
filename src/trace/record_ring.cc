#include "smp/trace/record_ring.h"

#include <stdexcept>

namespace smp {

RecordRing::RecordRing(std::size_t capacity)
    : capacity_(capacity), slots_(capacity > 0 ? new TraceRecord[capacity] : nullptr) {
  if (capacity == 0) throw std::invalid_argument("a trace ring needs a capacity of at least 1");
  static_assert(std::atomic<std::uint64_t>::is_always_lock_free);
}

}  // namespace smp
