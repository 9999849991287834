#pragma once
// MuJoCo's XML loader behind one lock: MuJoCo 2.2 keeps the last parsed model in a global (for
// mj_saveLastXML), so loads from several threads (smp sweep's workers) must take turns.
#include <mujoco/mujoco.h>

namespace smp::sim {

// mj_loadXML(filename, vfs, error, error_size), one call at a time in the process.
mjModel* load_xml_serialized(const char* filename, const mjVFS* vfs, char* error, int error_size);

}  // namespace smp::sim
