#include "smp/sim/mujoco_model.h"

#include <mujoco/mujoco.h>

#include <cstring>
#include <stdexcept>

#include "mujoco_load.h"

namespace smp::sim {

void MjModelDelete::operator()(mjModel_* m) const noexcept { mj_deleteModel(m); }
void MjDataDelete::operator()(mjData_* d) const noexcept { mj_deleteData(d); }

MjModelPtr compile_mjcf(const std::string& xml) {
  // A virtual file system is about 2 MB: on the heap, for the load only.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "smp_cell.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make the model's virtual file");
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = load_xml_serialized(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr)
    throw std::runtime_error(std::string("MuJoCo refused the cell's model: ") + error);
  return MjModelPtr(m);
}

MjDataPtr make_data(const mjModel_* m) {
  mjData* d = mj_makeData(m);
  if (d == nullptr) throw std::runtime_error("MuJoCo: cannot allocate the cell's data");
  return MjDataPtr(d);
}

int id_of(const mjModel_* m, int type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::runtime_error(std::string("MuJoCo model has no ") + name);
  return id;
}

Quat quat_from_xmat(const double* x) noexcept {
  Mat3 R;
  R << x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8];
  return Quat(R);
}

}  // namespace smp::sim
