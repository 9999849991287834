#pragma once
// Guarded move (paper, section 2.3): moves along a direction at a speed until the opposing force
// passes a threshold (debounced), raises `contact`, then holds a "stick" velocity that keeps
// contact; raises `contact_lost` once the tool has moved lost_distance along the direction after
// contact, and then stops. Faults: `over_force`, `no_contact` (see ContactMonitor); it stops.
// Reads the conditioned wrench (tool frame) and the tool position (task frame).
// Sensing outputs: "phase" (0 seeking, 1 maintaining, 2 lost, 3 fault), "force" (N, opposing),
// "travel" (m along the direction, since activation while seeking, since contact after; with
// lost_at_rest, after contact, to where the tool will come to rest).
#include "smp/primitives/contact_monitor.h"

namespace smp {

struct GuardedMoveParams : ContactParams {
  Vec3 direction = -Vec3::UnitZ();  // motion direction (normalised at construction)
  double speed = 0.005;             // m/s, approach speed
  Frame frame = Frame::kTool;       // frame of `direction`
};

class GuardedMove final : public PrimitiveBase<GuardedMove, GuardedMoveParams> {
 public:
  static constexpr auto kSensing = kContactSensing;
  static TypeDescription<Params> description();

  explicit GuardedMove(const Params& p);  // @throw ParamError

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

  ContactPhase phase() const noexcept { return monitor_.phase(); }

 private:
  ContactMonitor monitor_;
};

}  // namespace smp
