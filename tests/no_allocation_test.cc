// The control cycle allocates nothing: every primitive, built and reset during setup, runs
// 10,000 steps on scripted sensing that drives it through its phases and events, and the
// global operator new (replaced in tests/support) must not be called once.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include "smp/primitives/accommodation.h"
#include "smp/primitives/correlation.h"
#include "smp/primitives/dither.h"
#include "smp/primitives/gravity_compensation.h"
#include "smp/primitives/guarded_move.h"
#include "smp/primitives/hole_centering.h"
#include "smp/primitives/low_pass.h"
#include "smp/primitives/orientation_hold.h"
#include "smp/primitives/spiral_search.h"
#include "smp/primitives/sweep.h"
#include "smp/primitives/tare.h"
#include "smp/primitives/threshold.h"
#include "smp/primitives/velocity.h"
#include "support/alloc_counter.h"
#include "support/signals.h"

namespace smp {
namespace {

constexpr int kSteps = 10000;

// Sensing that passes every threshold in the library: a wrench swinging to +-60 N and +-3 N m
// with a 10-second period, and motion that moves the tool around (the primitives' own twist,
// test::advance, and here a tilt of 0.1 mrad a step about task x).
void script(Signals& s, int k) {
  const double phase = 2 * std::numbers::pi * k / 10000.0;
  s.wrench = Wrench(Vec3(60 * std::sin(phase), -60 * std::sin(phase), 60 * std::sin(phase)),
                    Vec3(3 * std::cos(phase), 0, 0));
  s.task_T_tool.orientation =
      (Quat(Eigen::AngleAxisd(1e-4, Vec3::UnitX())) * s.task_T_tool.orientation).normalized();
}

struct Case {
  const char* name;
  std::function<std::unique_ptr<Primitive>(const Signals&, const Dither&)> build;
};

TEST(NoAllocation, EveryPrimitiveStepsWithoutTouchingTheHeap) {
  const Wrench raw_wrench(Vec3(1, 2, 3), Vec3(0.1, 0.2, 0.3));
  const Case cases[] = {
      {"velocity", [](auto&, auto&) { return std::make_unique<Velocity>(Velocity::Params{.linear = Vec3(0, 0, -0.01)}); }},
      {"dither", [](auto&, auto&) { return std::make_unique<Dither>(Dither::Params{.linear_amplitude = Vec3(0.01, 0, 0), .frequency = 2}); }},
      {"guarded_move", [](auto&, auto&) { return std::make_unique<GuardedMove>(GuardedMove::Params{}); }},
      {"sweep", [](auto&, auto&) {
         Sweep::Params p;
         p.linear_amplitude = Vec3(0.01, 0, 0);
         return std::make_unique<Sweep>(p);
       }},
      {"correlation", [](auto& s, auto& d) { return std::make_unique<Correlation>(Correlation::Params{}, d, s); }},
      {"accommodation", [](auto&, auto&) {
         return std::make_unique<Accommodation>(Accommodation::Params{
             .matrix = Accommodation::diagonal(Vec3::Constant(1e-3), Vec3::Constant(1e-2)),
             .frame = Frame::kTask, .point = Vec3(0, 0, -0.05)});
       }},
      {"hole_centering", [](auto& s, auto& d) { return std::make_unique<HoleCentering>(HoleCentering::Params{}, d, s); }},
      {"spiral_search", [](auto&, auto&) { return std::make_unique<SpiralSearch>(SpiralSearch::Params{.max_radius = 0.003}); }},
      {"force_limit", [](auto&, auto&) { return std::make_unique<ForceLimit>(ForceLimit::Params{}); }},
      {"torque_limit", [](auto&, auto&) { return std::make_unique<TorqueLimit>(TorqueLimit::Params{}); }},
      {"distance_limit", [](auto&, auto&) { return std::make_unique<DistanceLimit>(DistanceLimit::Params{.limit = 1e-3}); }},
      {"rotation_limit", [](auto&, auto&) { return std::make_unique<RotationLimit>(RotationLimit::Params{.limit = 1e-3}); }},
      {"timeout", [](auto&, auto&) { return std::make_unique<Timeout>(Timeout::Params{.duration = 2.0}); }},
      {"tare", [&](auto&, auto&) { return std::make_unique<Tare>(Tare::Params{}, raw_wrench); }},
      {"gravity_compensation", [&](auto&, auto&) { return std::make_unique<GravityCompensation>(GravityCompensation::Params{.mass = 0.5}, raw_wrench); }},
      {"low_pass", [&](auto&, auto&) { return std::make_unique<LowPass>(LowPass::Params{.cutoff = 20}, raw_wrench); }},
      {"orientation_hold", [](auto&, auto&) { return std::make_unique<OrientationHold>(OrientationHold::Params{.axes = Vec3(1, 1, 1)}); }},
  };
  ASSERT_EQ(std::size(cases), 17u) << "a primitive type is missing from this test";

  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Signals s;
    Dither dither({.linear_amplitude = Vec3(0.004, 0, 0), .frequency = 1});
    std::unique_ptr<Primitive> p = c.build(s, dither);  // setup: may allocate
    dither.reset(s);
    p->reset(s);
    EventSet raised;
    test::AllocationScope scope;
    for (int k = 0; k < kSteps; ++k) {
      script(s, k);
      dither.step(s);
      p->step(s);
      for (int e = 0; e < static_cast<int>(Event::kCount); ++e) {
        if (p->output().events.contains(static_cast<Event>(e))) raised.insert(static_cast<Event>(e));
      }
      // The tool moves freely, then the world blocks it (a constraint for the correlation).
      test::advance(s, k < 8000 ? p->output().twist + dither.output().twist : Twist::Zero());
      if (k == 3000) p->reset(s);  // re-entering a state allocates nothing either
    }
    EXPECT_EQ(scope.allocations(), 0u);
    // The script exercised the event paths too, not only the quiet ones.
    EXPECT_EQ(raised.empty(), p->info().events.empty()) << raised.bits();
  }
}

TEST(NoAllocation, TheCounterSeesAnAllocation) {
  test::AllocationScope scope;
  auto p = std::make_unique<int>(3);
  EXPECT_EQ(scope.allocations(), 1u);
}

}  // namespace
}  // namespace smp
