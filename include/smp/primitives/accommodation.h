#pragma once
// Accommodation (linear perturbation, paper sections 2.2 and 4, Fig. 3): the damping controller's
// law  v_ref = v_cmd + A (w - w_d),  with a full 6x6 admittance A mapping the wrench [f; tau] to a
// twist [v; w]: force to linear velocity, torque to angular velocity, and the off-diagonal blocks
// (force to rotation, as a remote centre of compliance does). A and w_d are given in a named
// frame about a named point; the output is the perturbation A (w - w_d) re-expressed as a
// tool-frame twist about the tool point, summed into the reference velocity (sink kReference).
// A must be positive semi-definite in its symmetric part: then w . A w >= 0, the accommodation
// only ever yields to a contact wrench and never pushes energy into it.
#include <optional>
#include <string>

#include "smp/primitives/primitive_base.h"

namespace smp {

struct AccommodationParams {
  Mat6 matrix = Mat6::Zero();          // [(m/s)/N (m/s)/(N m); (rad/s)/N (rad/s)/(N m)]
  Frame frame = Frame::kTool;          // frame of matrix, point offset and desired wrench
  Vec3 point = Vec3::Zero();           // m, tool frame: the point A acts about
  Vec3 desired_force = Vec3::Zero();   // N, f_d in `frame`
  Vec3 desired_torque = Vec3::Zero();  // N m, tau_d in `frame` about `point`
};

class Accommodation final : public PrimitiveBase<Accommodation, AccommodationParams> {
 public:
  static TypeDescription<Params> description();

  // A diagonal admittance: linear (m/s)/N per axis, angular (rad/s)/(N m) per axis.
  static Mat6 diagonal(const Vec3& linear, const Vec3& angular);
  // Why a matrix cannot be an accommodation, or nothing if it can.
  static std::optional<std::string> matrix_problem(const Mat6& a);

  explicit Accommodation(const Params& p);  // @throw ParamError (bad entry, not PSD)

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

  // The perturbation for a wrench (tool frame, tool point) at a pose: tool-frame twist.
  Twist perturbation(const Wrench& w_tool, const Pose& task_T_tool) const noexcept;

 private:
  Wrench desired_;  // in p_.frame about p_.point
};

}  // namespace smp
