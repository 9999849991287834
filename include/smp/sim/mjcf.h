#pragma once
// The cell's layout (every fixed transform, from a WorldConfig) and its MuJoCo model as MJCF
// text. The model (task frame = MuJoCo's world frame):
//   table (plane, z = 0) and the receptacle (the part's fixture: its shapes), fixed;
//   servo_target: a mocap body, the servo's set point, welded to
//   flange: a free body (the robot's last link); with an arm (robot: puma560 or ur5e) instead, no
//   servo_target
//         and the flange fixed on the arm's link 6 (link1 ... link6 from the arm's base,
//         arm_mjcf.h); below it, joint-less,
//   tool: the sensor's tool side and the gripper, with the force/torque site `ft` at the
//         sensor's measuring point. The cell computes what MuJoCo's force and torque sensors
//         at that site would, but only when its sensor samples; the model has no <sensor>.
//   plug: the part, at the jaws' centre: through 3 slide + 3 hinge spring joints (compliant
//         grasp) or fixed (rigid grasp); its shapes collide with the world's.
// Contacts as measured for this cell: condim 3, margin 0, elliptic cone, Newton solver.
#include <array>
#include <string>
#include <string_view>

#include "smp/geometry/part_geometry.h"
#include "smp/sim/world_config.h"
#include "smp/spatial/pose.h"

namespace smp::sim {

namespace mjcf_names {
inline constexpr const char* kTarget = "servo_target";
inline constexpr const char* kFlange = "flange";
inline constexpr const char* kTool = "tool";
inline constexpr const char* kPlug = "plug";
inline constexpr const char* kSensorSite = "ft";
inline constexpr const char* kPlugTip = "plug_tip";  // site at the tool point, on the part
// Slides along the gripper's x, y, z, then hinges about them, all at the jaws' centre.
inline constexpr std::array<const char*, 6> kGraspJoints{"grasp_x",  "grasp_y",  "grasp_z",
                                                         "grasp_rx", "grasp_ry", "grasp_rz"};
}  // namespace mjcf_names

// The part and its fixture of the world's part.kind (part_geometry.h); throws
// std::invalid_argument for a config that makes no fitting pair.
geometry::PartGeometry make_part_geometry(const WorldConfig& c);

struct CellLayout {
  geometry::PartGeometry geometry;
  Pose task_T_receptacle;    // the mating face's centre, z up, the hole's x along x turned by yaw
  Pose flange_T_sensor;      // the sensor's measuring point (site ft), flange frame
  Pose sensor_T_grasp;       // the jaws' centre = the plug body's origin when as grasped
  Pose grasp_T_tool;         // the plug tip's centre (the tool point), plug body frame
  Pose flange_T_tool;        // = flange_T_sensor * sensor_T_grasp * grasp_T_tool
  Pose task_T_tool_start;    // where the tool starts: nominal start pose with its error
  Pose task_T_flange_start;  // the same, for the flange
};

// Throws std::invalid_argument for an invalid config (see validate()).
CellLayout make_layout(const WorldConfig& c);

// What the model is for: the physics, or pictures of it. kRendering adds what only a camera
// sees: lights, a gridded table, the flange, the sensor and the gripper's jaws as visual geoms
// (group 1, colliding with nothing, weighing nothing: every body's inertia is explicit). Its
// bodies, joints and collision geoms are the physics model's.
enum class MjcfPurpose { kPhysics, kRendering };

// MJCF text of the cell (loads with mj_loadXML through a virtual file).
std::string make_mjcf(const WorldConfig& c, const CellLayout& layout,
                      MjcfPurpose purpose = MjcfPurpose::kPhysics);

}  // namespace smp::sim
