#include "smp/montecarlo/out_folder.h"

#include <ctime>
#include <filesystem>

namespace smp::montecarlo {

std::string default_out_folder(const std::string& name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return (std::filesystem::path("runs") / (name.empty() ? stamp : name + "-" + stamp)).string();
}

}  // namespace smp::montecarlo
