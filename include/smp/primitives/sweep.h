#pragma once
// Sweep (paper, section 2.3): a guarded move whose seeking motion is a coordinated sinusoidal
// linear + angular trajectory (shaped to acquire contact with an edge) on top of an approach
// velocity along a direction:
//   seeking:     v = approach_speed d + A sin(2 pi f (t - t0) + phase),  A = [linear; angular]
//   maintaining: v = stick_speed d  (the maintenance velocity offset, the sinusoid stops)
// Contact, contact loss and the faults are the guarded move's (see ContactMonitor), with the
// opposing force measured along d. Reads the conditioned wrench (tool frame) and the pose.
// Sensing outputs: "phase", "force" (N, opposing), "travel" (m), as GuardedMove.
#include "smp/primitives/contact_monitor.h"

namespace smp {

struct SweepParams : ContactParams {
  Vec3 direction = -Vec3::UnitZ();        // approach and maintenance direction (normalised)
  double approach_speed = 0.002;          // m/s along direction while sweeping
  Vec3 linear_amplitude = Vec3::Zero();   // m/s, peak of the sinusoid's linear part
  Vec3 angular_amplitude = Vec3::Zero();  // rad/s, peak of its angular part
  double frequency = 1.0;                 // Hz
  double phase = 0.0;                     // rad, at activation
  Frame frame = Frame::kTool;             // frame of direction and amplitudes
};

class Sweep final : public PrimitiveBase<Sweep, SweepParams> {
 public:
  static constexpr auto kSensing = kContactSensing;
  static TypeDescription<Params> description();

  explicit Sweep(const Params& p);  // @throw ParamError

  void reset(const Signals& s) noexcept override;
  void step(const Signals& s) noexcept override;

  ContactPhase phase() const noexcept { return monitor_.phase(); }

 private:
  Vec6 amplitude_;  // [linear; angular] in p_.frame
  ContactMonitor monitor_;
  double t0_ = 0.0;  // s, activation time
};

}  // namespace smp
