#pragma once
// MuJoCo's model and data owned by smart pointers, and MJCF text compiled into a model: the
// cell's physics (cell.cc) and its renderer (render/) load the same text the same way.
#include <memory>
#include <string>

#include "smp/spatial/types.h"

struct mjModel_;
struct mjData_;

namespace smp::sim {

struct MjModelDelete {
  void operator()(mjModel_* m) const noexcept;
};
struct MjDataDelete {
  void operator()(mjData_* d) const noexcept;
};
using MjModelPtr = std::unique_ptr<mjModel_, MjModelDelete>;
using MjDataPtr = std::unique_ptr<mjData_, MjDataDelete>;

// Compiles MJCF text through a virtual file, one load at a time in the process (MuJoCo 2.2's
// loader keeps a global). @throw std::runtime_error "MuJoCo refused the cell's model: ..."
MjModelPtr compile_mjcf(const std::string& xml);
// @throw std::runtime_error when MuJoCo cannot allocate it.
MjDataPtr make_data(const mjModel_* m);

// The id of the model's element of that type (mjOBJ_BODY, ...) and name.
// @throw std::runtime_error "MuJoCo model has no NAME".
int id_of(const mjModel_* m, int type, const char* name);

// The rotation of MuJoCo's row-major 3x3 matrix (xmat, site_xmat, ...).
Quat quat_from_xmat(const double* xmat) noexcept;

}  // namespace smp::sim
