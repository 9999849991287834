#include "mujoco_load.h"

#include <mutex>

namespace smp::sim {

mjModel* load_xml_serialized(const char* filename, const mjVFS* vfs, char* error, int error_size) {
  static std::mutex loader;
  const std::lock_guard<std::mutex> lock(loader);
  return mj_loadXML(filename, vfs, error, error_size);
}

}  // namespace smp::sim
