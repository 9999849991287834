#include "smp/primitives/accommodation.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

namespace smp {

TypeDescription<AccommodationParams> Accommodation::description() {
  using P = Params;
  return {
      .type = "accommodation",
      .summary = "damping controller: v_ref = v_cmd + A (w - w_d)",
      .inputs = {{"wrench", SignalKind::kSensor, "conditioned wrench, tool frame"},
                 {"command", SignalKind::kAction, "commanded velocity v_cmd, passed through"}},
      .output = OutputKind::kAction,
      .sink = ActionSink::kReference,
      .params = {matrix6("matrix", &P::matrix, "admittance A, wrench [f; tau] to twist [v; w]"),
                 choice<&P::frame>("frame", "frame A and the desired wrench are given in"),
                 vector3("point", &P::point, Quantity::kLength, Range::closed(0, 1),
                         "point A acts about, tool frame (a remote centre of compliance)"),
                 vector3("desired_force", &P::desired_force, Quantity::kForce,
                         Range::closed(0, 1000), "force the accommodation settles to"),
                 vector3("desired_torque", &P::desired_torque, Quantity::kTorque,
                         Range::closed(0, 100), "torque the accommodation settles to")},
  };
}

Mat6 Accommodation::diagonal(const Vec3& linear, const Vec3& angular) {
  Vec6 d;
  d << linear, angular;
  return d.asDiagonal();
}

std::optional<std::string> Accommodation::matrix_problem(const Mat6& a) {
  if (!a.allFinite()) return std::string("has a non-finite entry");
  const Mat6 symmetric = 0.5 * (a + a.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(symmetric);
  const double smallest = eig.eigenvalues()(0);
  // Rounding tolerance relative to the matrix's size: entries are typically 1e-4..1e-2.
  if (smallest < -1e-9 * std::max(a.norm(), 1e-12)) {
    const Vec6 v = eig.eigenvectors().col(0);
    return fmt::format(
        "is not positive semi-definite in its symmetric part: smallest eigenvalue {:.6g} along "
        "[{:.3g}, {:.3g}, {:.3g}, {:.3g}, {:.3g}, {:.3g}] (a wrench there would be pushed back, "
        "not yielded to)",
        smallest, v(0), v(1), v(2), v(3), v(4), v(5));
  }
  return std::nullopt;
}

Accommodation::Accommodation(const Params& p)
    : PrimitiveBase(p), desired_(p.desired_force, p.desired_torque) {
  if (auto problem = matrix_problem(p_.matrix)) reject("matrix", *problem);
}

void Accommodation::reset(const Signals&) noexcept { out_ = Output{}; }

Twist Accommodation::perturbation(const Wrench& w_tool, const Pose& task_T_tool) const noexcept {
  const Mat3 frame_R_tool = rotation_between(p_.frame, Frame::kTool, task_T_tool);
  // The wrench about the point, in the matrix's frame.
  const Wrench w = w_tool.shifted(p_.point).rotated(frame_R_tool);
  const Twist dv_at_point(Vec6(p_.matrix * (w.vector - desired_.vector)));
  // Back to the tool frame, then the same motion seen at the tool point.
  return dv_at_point.rotated(frame_R_tool.transpose()).shifted(-p_.point);
}

void Accommodation::step(const Signals& s) noexcept {
  out_.events.clear();
  out_.twist = perturbation(s.wrench, s.task_T_tool);
}

}  // namespace smp
