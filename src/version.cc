#include "smp/version.h"

namespace smp {

std::string_view version() noexcept { return SMP_VERSION; }

}  // namespace smp
