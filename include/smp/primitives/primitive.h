#pragma once
// The primitive model (Morrow & Khosla 1995, section 2.2, Table 1). A primitive has up to two
// inputs (sensor or action signals) and one output (sensing or action); its class follows from
// those kinds. Configuration (Params, validated at construction) is apart from run-time state
// (cleared by reset() when the primitive becomes active). step() is noexcept, allocation-free,
// and touches no string: everything it reads is bound before the first cycle.
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "smp/primitives/event.h"
#include "smp/config/params.h"
#include "smp/spatial/pose.h"

namespace smp {

template <>
struct ChoiceNames<Frame> {
  static constexpr std::array<std::string_view, 2> names{"tool", "task"};
};

enum class SignalKind { kSensor, kAction };
enum class OutputKind { kSensing, kAction };

// Table 1's classes.
enum class PrimitiveClass {
  kSensorFusion,       // sensor, sensor -> sensing
  kReactivePlanning,   // sensor, sensor -> action
  kActiveSensing,      // sensor or action, action -> sensing
  kPerturbation,       // sensor, action -> action (linear or nonlinear)
  kComplexTrajectory,  // action, action -> action (and pure trajectory sources)
};
std::string_view class_name(PrimitiveClass c) noexcept;
// Table 1 lookup; a primitive with no action input and an action output is a trajectory source.
PrimitiveClass classify(std::span<const SignalKind> inputs, OutputKind output) noexcept;

// Where an action output goes in the cycle: the commanded velocity v_cmd, or the reference
// velocity v_ref = v_cmd + (sum of reference terms), i.e. after the damping controller.
enum class ActionSink { kNone, kCommand, kReference };

struct PortInfo {
  std::string_view name;  // "wrench", "command", ...
  SignalKind kind;
  std::string_view doc;
  // Non-empty: the port reads another instance's output, of this type, named in a skill file
  // under the port's name ("command: wiggle"). Empty: the port reads the cycle's bus.
  std::string_view instance_type = {};
};

// A scalar sensing output: its name (read in a skill file as INSTANCE.NAME) and quantity.
struct SensingInfo {
  std::string_view name;
  Quantity quantity = Quantity::kDimensionless;
  bool operator==(const SensingInfo&) const = default;
};

// Everything a loader needs to check a use of a primitive type without building one.
struct PrimitiveInfo {
  std::string_view type;     // "guarded_move"
  std::string_view summary;  // one line
  std::vector<PortInfo> inputs;
  OutputKind output = OutputKind::kAction;
  ActionSink sink = ActionSink::kCommand;
  std::vector<SensingInfo> sensing_outputs;  // scalar outputs, in slot order
  EventSet events;                                // every event this type can raise
  std::vector<ParamInfo> params;

  PrimitiveClass primitive_class() const noexcept {
    std::array<SignalKind, 2> k{};
    for (std::size_t i = 0; i < inputs.size() && i < 2; ++i) k[i] = inputs[i].kind;
    return classify(std::span(k.data(), std::min<std::size_t>(inputs.size(), 2)), output);
  }
};

// The cycle's signal bus: the conditioned sensing and the previous cycle's commands. Owned by
// the cycle, so primitives may keep pointers into it. Tool-frame vectors are about the tool point.
struct Signals {
  std::int64_t cycle = 0;  // control cycles since the skill started
  double t = 0.0;        // s, time since the skill started: cycle * dt, never a running sum
  double dt = 1e-3;      // s, control period
  Pose task_T_tool;      // tool pose in the task frame
  Twist twist;           // measured tool twist, tool frame
  Wrench wrench;         // conditioned wrench the world applies to the tool, tool frame
  Twist v_cmd_prev;      // previous cycle's commanded velocity, tool frame
  Twist v_ref_prev;      // previous cycle's reference velocity, tool frame (one-sample delay)
};

inline constexpr std::size_t kMaxSensingOutputs = 4;
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// What a primitive produced in its last step.
struct Output {
  Twist twist;    // action output, tool frame (zero for sensing primitives)
  Wrench wrench;  // conditioned wrench (sensor-fusion primitives only), tool frame
  std::array<double, kMaxSensingOutputs> sensing{kNoValue, kNoValue, kNoValue, kNoValue};
  EventSet events;  // raised in this step
};

class Primitive {
 public:
  virtual ~Primitive() = default;
  Primitive() = default;
  Primitive(const Primitive&) = delete;
  Primitive& operator=(const Primitive&) = delete;

  virtual const PrimitiveInfo& info() const noexcept = 0;
  // The primitive becomes active (skill state entry): inner state cleared, s is this cycle's bus.
  virtual void reset(const Signals& s) noexcept = 0;
  // One control cycle: reads s and its bound inputs, writes output(). Never throws or allocates.
  virtual void step(const Signals& s) noexcept = 0;

  const Output& output() const noexcept { return out_; }

 protected:
  Output out_;
};

}  // namespace smp
