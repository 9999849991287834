#pragma once
// Cell: the simulated D-connector assembly cell (Morrow & Khosla 1995, sections 3.2 and 5) in
// MuJoCo 2.2.2, behind the robot interface a hardware driver implements too.
//
// The robot (world: robot) is a cartesian velocity servo or an arm (PUMA 560, UR5e). write() sets
// the reference twist, limited in velocity and acceleration (ServoSetPoint), which reaches the
// servo servo.dead_time later (CommandDelay: the controller's latency). Cartesian servo:
// advance() integrates it into the set pose of a mocap target welded to the flange and steps
// the physics. Arm: advance() turns the commanded twist into joint references by resolved rate
// and servos the joints at every physics step (ArmServo, arm_servo.h). read() reports what the
// robot's own sensing would: the time, the tool pose from the flange (as the joint encoders would
// give it: the nominal grasp, not the part's true pose), the flange's measured twist at the tool
// point, and the latest sample of the force/torque sensor. That sample is the wrench the world
// applies to the tool (the part, the gripper and the sensor's tool side), tool frame, about the
// tool point, including the tool's weight and inertia, then passed through the SensorModel (bias,
// drift, noise, quantization, sample rate). Frames: see world_config.h.
//
// Ground truth the skill never sees is below, under "truth"; it reflects the physics state of
// the last step (forces and contacts) or the state now (poses, depth).
//
// read(), write() and advance() allocate nothing and never throw. halt() (any thread: the
// real-time runner's watchdog) makes the servo's reference zero from the next physics step on,
// whatever is written later.
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "smp/robot/robot_io.h"
#include "smp/sim/command_delay.h"
#include "smp/sim/mjcf.h"
#include "smp/sim/pin_friction.h"
#include "smp/sim/sensor_model.h"
#include "smp/sim/servo_set_point.h"

struct mjModel_;
struct mjData_;

namespace smp::sim {

class ArmServo;
class ModelCache;

// The ground truth of the plug in the receptacle at one instant (Cell::truth()), all from the
// same pose: the trace's truth columns and a summary's seated and depth.
struct CellTruth {
  double depth = 0.0;       // m, insertion_depth()
  bool seated = false;      // seated()
  Vec3 tip = Vec3::Zero();  // m, the plug's tip in the receptacle's frame
  double yaw = 0.0;         // rad, the plug's x axis about the receptacle's z, from its x
  double tilt = 0.0;        // rad, tilt()
  Quat orientation = Quat::Identity();  // receptacle_R_part: the plug's tip frame's orientation
};

class Cell final : public SimulatedRobot, public Haltable {
 public:
  // Builds and loads the model (from `models` when given: model_cache.h; the same model);
  // throws std::invalid_argument for a bad config and std::runtime_error if MuJoCo refuses the
  // model.
  explicit Cell(const WorldConfig& config, ModelCache* models = nullptr);
  ~Cell() override;
  Cell(const Cell&) = delete;
  Cell& operator=(const Cell&) = delete;

  void read(RobotState& state) noexcept override;
  void write(const Twist& v_ref_tool) noexcept override;
  // Advances by dt (s), a whole number of physics steps (rounded to the nearest, at least one).
  void advance(double dt) noexcept override;
  void halt() noexcept override { halted_.store(true, std::memory_order_relaxed); }
  bool halted() const noexcept { return halted_.load(std::memory_order_relaxed); }

  const WorldConfig& config() const noexcept { return config_; }
  const CellLayout& layout() const noexcept { return layout_; }
  double time() const noexcept { return static_cast<double>(steps_) * timestep_; }  // s
  std::int64_t steps() const noexcept { return steps_; }  // physics steps since the start

  // What a gravity compensation needs to know about the tool beyond the sensor: its mass (kg)
  // and centre of mass (m, tool frame, from the tool point) with the part as grasped.
  double tool_mass() const noexcept { return tool_mass_; }
  const Vec3& tool_center_of_mass() const noexcept { return tool_com_; }

  // ---- truth ----
  CellTruth truth() const noexcept;  // the values below, at once; allocates nothing
  Pose part_pose() const noexcept;   // task_T_part: the true pose of the plug's tip frame
  // m, how far the plug's tip is below the mating face, while the tip's centre is inside the
  // cavity's outline (else 0).
  double insertion_depth() const noexcept;
  double tilt() const noexcept;            // rad, between the plug's axis and the cavity's
  bool seated() const noexcept;            // depth within tolerance of full, tilt within its own
  Vec3 contact_force() const noexcept;     // N, task frame: sum of contact forces on the plug
  Wrench contact_wrench() const noexcept;  // N, N m: the same, tool frame, about the tool point
  // N, N m: the true wrench behind the latest sample (what the sensor model was given).
  const Wrench& true_wrench() const noexcept { return wrench_; }
  double penetration() const noexcept;  // m, deepest contact penetration (>= 0)
  int contacts() const noexcept;        // number of contacts on the plug
  // The part's pose in the gripper relative to where it was grasped (spring deflection plus
  // slip), in the jaws' frame; and the slip alone: how far the friction hold has slid
  // [x y z rx ry rz], m and rad (zero for a rigid grasp).
  Pose grasp_offset() const noexcept;
  Vec6 grasp_slip() const noexcept;
  // The part has slid out of the jaws: its slip is past the geometry's grip_reach (never for a
  // rigid grasp). The simulation holds it on by the springs still; a real part would fall.
  bool part_left_gripper() const noexcept;
  double pin_force() const noexcept { return pin_.force(); }  // N, along +z on the plug
  bool finite() const noexcept;                               // the whole physics state is finite
  int mujoco_warnings() const noexcept;  // warnings MuJoCo raised (buffers full, instability)
  std::span<const double> qpos() const noexcept;  // the physics state, for traces
  std::span<const double> qvel() const noexcept;
  const ServoSetPoint& servo() const noexcept { return servo_; }
  // The arm's servo (its resolved rate's damping, manipulability and limits, its joint
  // references and gains); nullptr for the cartesian servo.
  const ArmServo* arm() const noexcept { return arm_.get(); }

  // Profiling for the benchmark: wall time spent inside MuJoCo's step functions (mj_step1,
  // mj_step2 or its parts), the rest of read/write/advance being the cell's own. Off by default.
  struct Profile {
    double mujoco_seconds = 0.0;  // s of wall time
    std::int64_t steps = 0;       // physics steps profiled
  };
  void set_profiling(bool on) noexcept { profiling_ = on; }
  const Profile& profile() const noexcept { return profile_; }

 private:
  Pose flange_pose() const noexcept;  // from the free joint's or the arm's qpos (current)
  Pose tool_pose() const noexcept { return flange_pose() * layout_.flange_T_tool; }
  // The truth of one part pose (task_T_part): its tip in the receptacle's frame (m), the depth
  // of that tip (m), the tilt (rad) and whether a depth and tilt are seated.
  Vec3 tip_in_receptacle(const Pose& part) const noexcept;
  double depth_of(const Vec3& tip) const noexcept;
  double tilt_of(const Pose& part) const noexcept;
  bool seated_at(double depth, double tilt) const noexcept;
  // Positions of the state now, once per step; the state itself is left bit for bit as it was.
  void refresh_kinematics() const noexcept;
  Wrench contact_wrench_task_about(const Vec3& point) const noexcept;  // task frame
  void step_physics() noexcept;
  void apply_pin_friction() noexcept;
  void apply_friction_hold() noexcept;
  void measure_wrench() noexcept;  // into wrench_, from the state the last forward pass saw
  template <class F>
  void mujoco(F&& f) noexcept;  // runs f, timed into profile_ when profiling

  WorldConfig config_;
  CellLayout layout_;
  Pose tool_T_flange_;  // layout_.flange_T_tool inverted
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  bool pooled_ = false;  // d_ is given back to this thread's data pool (data_pool.h) at the end
  double timestep_;  // s
  std::int64_t steps_ = 0;
  mutable bool kinematics_fresh_ = true;
  mutable std::vector<double> qpos_kept_;  // refresh_kinematics() puts qpos back from here
  ServoSetPoint servo_;
  CommandDelay delay_;  // servo.dead_time: the written references on their way to the servo
  bool delayed_;        // dead_time > 0 (else a write reaches the servo's next step directly)
  std::unique_ptr<ArmServo> arm_;  // robot: puma560 or ur5e only
  SensorModel sensor_;
  PinFriction pin_;
  double tool_mass_ = 0.0;
  Vec3 tool_com_ = Vec3::Zero();
  Wrench wrench_;  // the true wrench of the latest sample
  bool profiling_ = false;
  Profile profile_;
  std::atomic<bool> halted_{false};  // set by halt(), from any thread

  // MuJoCo indices
  int flange_body_ = -1, tool_body_ = -1, plug_body_ = -1, mocap_ = -1;
  int flange_qpos_ = -1, flange_dof_ = -1;  // the free joint (cartesian servo only)
  int site_ = -1;                           // the sensor's site
  int tip_site_ = -1;
  int grasp_qpos_[6] = {-1, -1, -1, -1, -1, -1};  // -1: rigid grasp
  double grasp_spring0_[6] = {0, 0, 0, 0, 0, 0};  // rest positions as grasped
};

}  // namespace smp::sim
