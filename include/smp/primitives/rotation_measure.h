#pragma once
// The rotation of the tool from a held orientation, as OrientationHold and RotationLimit measure
// it: theta = S (rotation vector of now * held^T), task frame, where S keeps the components
// `axes` marks with 1 (0: left out), the axes taken in `frame`.
#include <Eigen/Geometry>

#include "smp/primitives/primitive.h"

namespace smp {

// rad, task frame: the held components of the rotation from `held` to s.task_T_tool's
// orientation (both task_R_tool).
inline Vec3 held_rotation(const Quat& held, const Vec3& axes, Frame frame,
                          const Signals& s) noexcept {
  const Eigen::AngleAxisd error(s.task_T_tool.orientation * held.conjugate());  // angle in [0, pi]
  const Vec3 theta = error.angle() * error.axis();                              // rad, task frame
  const Mat3 frame_R_task = rotation_between(frame, Frame::kTask, s.task_T_tool);
  return frame_R_task.transpose() * axes.cwiseProduct(frame_R_task * theta);
}

}  // namespace smp
