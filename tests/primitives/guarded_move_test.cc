#include "smp/primitives/guarded_move.h"

#include <gtest/gtest.h>

#include <numbers>

#include "support/alloc_counter.h"
#include "support/signals.h"

namespace smp {
namespace {

GuardedMove::Params down() {
  GuardedMove::Params p;
  p.direction = Vec3(0, 0, -2);  // any length: normalised
  p.speed = 0.005;
  p.force_threshold = 2.0;
  p.debounce = 0.02;  // 20 samples at 1 kHz
  p.stick_speed = 0.002;
  p.lost_distance = 0.010105;
  p.max_force = 40.0;
  p.max_distance = 0.05012;
  return p;
}

// The world pushes the tool up (+z) with 0.5 N per sample after sample 100 (up to 10 N): the
// force first reaches the 2 N threshold at sample 104, so contact is due 20 samples later, at 124.
TEST(GuardedMove, ContactRisesOnTheFirstSampleAfterTheDebounceTime) {
  GuardedMove g(down());
  Signals s;
  g.reset(s);
  int contact_at = -1;
  for (int k = 0; k <= 200; ++k) {
    s.wrench = Wrench(Vec3(0, 0, std::min(10.0, 0.5 * std::max(0, k - 100))), Vec3::Zero());
    g.step(s);
    if (g.output().events.contains(Event::kContact)) {
      ASSERT_EQ(contact_at, -1) << "contact raised twice";
      contact_at = k;
    }
    if (k < 124) {
      ASSERT_EQ(g.phase(), ContactPhase::kSeeking) << k;
      ASSERT_NEAR(g.output().twist.linear().z(), -0.005, 1e-15);
    }
    test::advance(s, g.output().twist);
  }
  EXPECT_EQ(contact_at, 124);
  EXPECT_EQ(g.phase(), ContactPhase::kMaintaining);
  EXPECT_NEAR(g.output().twist.linear().z(), -0.002, 1e-15);  // stick velocity
}

TEST(GuardedMove, ForceDippingBelowThresholdRestartsTheDebounce) {
  GuardedMove g(down());
  Signals s;
  g.reset(s);
  int contact_at = -1;
  for (int k = 0; k <= 100 && contact_at < 0; ++k) {
    const bool chatter = k == 15;  // one sample below threshold
    s.wrench = Wrench(Vec3(0, 0, k >= 5 && !chatter ? 3.0 : 0.0), Vec3::Zero());
    g.step(s);
    if (g.output().events.contains(Event::kContact)) contact_at = k;
    s.t += s.dt;
  }
  EXPECT_EQ(contact_at, 16 + 20);
}

TEST(GuardedMove, ContactLostAfterTheSetDistanceAndNotBefore) {
  GuardedMove g(down());
  Signals s;
  g.reset(s);
  int contact_at = -1, lost_at = -1;
  for (int k = 0; k < 20000 && lost_at < 0; ++k) {
    // A surface that pushes back until contact, then falls away (the part rose past the edge).
    s.wrench = Wrench(Vec3(0, 0, contact_at < 0 ? 5.0 : 0.0), Vec3::Zero());
    g.step(s);
    if (g.output().events.contains(Event::kContact)) contact_at = k;
    if (g.output().events.contains(Event::kContactLost)) lost_at = k;
    test::advance(s, g.output().twist);
  }
  ASSERT_EQ(contact_at, 20);
  // Travel after contact grows 2e-6 m per sample; the first sample past 0.010105 m is n = 5053.
  EXPECT_EQ(lost_at - contact_at, 5053);
  EXPECT_EQ(g.phase(), ContactPhase::kLost);
  EXPECT_EQ(g.output().twist.vector.norm(), 0.0);  // stops after losing contact
}

TEST(GuardedMove, OverForceIsAFaultAndStops) {
  GuardedMove g(down());
  Signals s;
  g.reset(s);
  int fault_at = -1;
  for (int k = 0; k < 200; ++k) {
    s.wrench = Wrench(Vec3(0, 0, 0.5 * k), Vec3::Zero());  // 40 N at k = 80, above it from 81
    g.step(s);
    if (g.output().events.contains(Event::kOverForce)) {
      ASSERT_EQ(fault_at, -1);
      fault_at = k;
    }
    s.t += s.dt;
  }
  EXPECT_EQ(fault_at, 81);
  EXPECT_EQ(g.phase(), ContactPhase::kFault);
  EXPECT_EQ(g.output().twist.vector.norm(), 0.0);
}

TEST(GuardedMove, NoContactWithinTheMaximumDistanceIsAFault) {
  GuardedMove g(down());
  Signals s;
  g.reset(s);
  int fault_at = -1;
  for (int k = 0; k < 20000 && fault_at < 0; ++k) {
    g.step(s);
    if (g.output().events.contains(Event::kNoContact)) fault_at = k;
    test::advance(s, g.output().twist);
  }
  // 5e-6 m per sample; the first sample past 0.05012 m is 10025.
  EXPECT_EQ(fault_at, 10025);
  EXPECT_EQ(g.output().twist.vector.norm(), 0.0);
}

TEST(GuardedMove, TaskFrameDirectionWithATiltedTool) {
  GuardedMove::Params p = down();
  p.frame = Frame::kTask;
  GuardedMove g(p);
  Signals s;
  s.task_T_tool.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));
  g.reset(s);
  // The tool's y axis is task +z, so moving along task -z is moving along tool -y.
  s.wrench = Wrench(Vec3(0, 3.0, 0), Vec3::Zero());  // the world pushes the tool along task +z
  g.step(s);
  EXPECT_NEAR(g.output().twist.linear().y(), -0.005, 1e-15);
  EXPECT_NEAR(g.output().sensing[1], 3.0, 1e-12);  // opposing force
}

TEST(GuardedMove, RefusesBadParameters) {
  auto expect_bad = [](GuardedMove::Params p, const char* param) {
    try {
      GuardedMove g(p);
      ADD_FAILURE() << "accepted a bad " << param;
    } catch (const ParamError& e) {
      EXPECT_EQ(e.param(), param) << e.what();
    }
  };
  GuardedMove::Params p = down();
  p.direction = Vec3::Zero();
  expect_bad(p, "direction");
  p = down();
  p.speed = 0;
  expect_bad(p, "speed");
  p = down();
  p.max_force = 1.0;
  expect_bad(p, "max_force");
  p = down();
  p.debounce = NAN;
  expect_bad(p, "debounce");
  p = down();
  p.direction = Vec3::Zero();
  try {
    GuardedMove g(p);
  } catch (const ParamError& e) {
    EXPECT_STREQ(
        e.what(),
        "guarded_move: parameter 'direction' = [0, 0, 0] has norm 0, out of range (0, inf)");
  }
}

TEST(GuardedMove, DescribesItsPortsAndEvents) {
  const PrimitiveInfo& info = GuardedMove::describe();
  EXPECT_EQ(info.primitive_class(), PrimitiveClass::kReactivePlanning);
  EXPECT_TRUE(info.events.contains(Event::kContactLost));
  EXPECT_FALSE(info.events.contains(Event::kGoal));
  EXPECT_EQ(info.params.size(), 12u);  // its 3 and the 9 contact parameters
}

}  // namespace
}  // namespace smp

namespace smp {
namespace {

// A servo that lags its commands: a first-order lag of time constant tau (s) on the velocity,
// the tool's position its integral. What the guarded move asked for is the reference; the tool
// gets there tau later, so once the commands stop it comes to rest where the reference's
// integral is (a lag of unit gain loses no travel).
struct LaggingServo {
  double tau;
  Vec3 velocity = Vec3::Zero();  // m/s, task frame
  void advance(Signals& s, const Twist& v_ref) {
    velocity += (Vec3(v_ref.linear()) - velocity) * (1.0 - std::exp(-s.dt / tau));
    s.task_T_tool.position += velocity * s.dt;
    s.twist = Twist(velocity, Vec3::Zero());
    s.v_cmd_prev = s.v_ref_prev = v_ref;
    s.t = static_cast<double>(++s.cycle) * s.dt;
  }
};

// A guarded move along +y at `speed` (m/s, approach and stick), contact at 2 N at once, lost
// 8.9 mm after it: the edge search of the fast D-sub skills, for a wall at y = 0.
GuardedMove::Params along_the_wall(double speed) {
  GuardedMove::Params p;
  p.direction = Vec3::UnitY();
  p.speed = speed;
  p.stick_speed = speed;
  p.force_threshold = 2.0;
  p.debounce = 0.0;
  p.lost_distance = 0.0089;
  p.max_force = 1000.0;
  return p;
}

// Along +y at 40 mm/s, a wall at y = 0 pushing back until the tool is 2 mm past it (an edge the
// tool slides over), contact_lost at 8.9 mm after contact; then the robot is stopped. Returns
// where the tool comes to rest, m from the contact point.
double rest_after_contact_lost(bool at_rest, double tau) {
  GuardedMove::Params p = along_the_wall(0.04);
  p.lost_at_rest = at_rest;
  GuardedMove g(p);
  Signals s;
  s.task_T_tool.position = Vec3(0, -0.005, 0);
  g.reset(s);
  LaggingServo servo{tau};
  double contact_y = NAN;
  for (int k = 0; k < 2000 && g.phase() != ContactPhase::kLost; ++k) {
    const double y = s.task_T_tool.position.y();
    s.wrench = Wrench(Vec3(0, y > 0.0 && y < 0.002 ? -5.0 : 0.0, 0), Vec3::Zero());
    g.step(s);
    if (g.output().events.contains(Event::kContact)) contact_y = y;
    servo.advance(s, g.output().twist);
  }
  EXPECT_EQ(g.phase(), ContactPhase::kLost);
  for (int k = 0; k < 3000; ++k) servo.advance(s, Twist::Zero());  // stopped: the lag dies out
  return s.task_T_tool.position.y() - contact_y;
}

TEST(GuardedMove, LostAtRestEndsTheMoveWhereTheToolComesToRestWhateverTheServosLag) {
  for (const double tau : {0.002, 0.01, 0.04}) {  // s
    // Counted where the tool is, the lag carries it v tau further (40 mm/s x 40 ms: 1.6 mm).
    const double measured = rest_after_contact_lost(false, tau);
    EXPECT_NEAR(measured, 0.0089 + 0.04 * tau, 0.04 * 1e-3 + 1e-5) << tau;
    // Counted where it will come to rest: lost_distance, to a period's travel (0.04 mm).
    EXPECT_NEAR(rest_after_contact_lost(true, tau), 0.0089, 0.04 * 1e-3 + 1e-6) << tau;
  }
}

// Along +y at 10 mm/s (an ideal servo), a wall at y = 0 pushing back until the tool is 2 mm past
// it; from contact the tool turns at 0.5 rad/s about `turn_axis` (task frame) to `turn` rad and
// holds it, as a yaw accommodation turns a plug that met the wall by one end until its face
// lies flat. Returns the tool's travel along y from contact to contact_lost (m); `allocations`,
// if given, gets how many heap allocations the steps made.
double travel_to_contact_lost(double align_arm, const Vec3& turn_axis, double turn,
                              std::size_t* allocations = nullptr) {
  GuardedMove::Params p = along_the_wall(0.01);
  p.align_arm = align_arm;
  p.align_axis = Vec3(0, 0, 2);  // any length: normalised
  GuardedMove g(p);
  Signals s;
  s.task_T_tool.position = Vec3(0, -0.001, 0);
  g.reset(s);
  double contact_y = NAN, turned = 0.0;
  const test::AllocationScope scope;
  for (int k = 0; k < 5000 && g.phase() != ContactPhase::kLost; ++k) {
    const double y = s.task_T_tool.position.y();
    s.wrench = Wrench(Vec3(0, y > 0.0 && y < 0.002 ? -5.0 : 0.0, 0), Vec3::Zero());
    g.step(s);
    if (g.output().events.contains(Event::kContact)) contact_y = y;
    if (!std::isnan(contact_y) && turned != turn) {  // toward turn, 0.5 rad/s
      turned = turn > 0 ? std::min(turn, turned + 0.5 * s.dt) : std::max(turn, turned - 0.5 * s.dt);
      s.task_T_tool.orientation = Quat(Eigen::AngleAxisd(turned, turn_axis.normalized()));
    }
    test::advance(s, g.output().twist);
  }
  if (allocations != nullptr) *allocations = scope.allocations();
  EXPECT_EQ(g.phase(), ContactPhase::kLost);
  return s.task_T_tool.position.y() - contact_y;
}

TEST(GuardedMove, AlignArmCountsFromWhereTheTurnedFaceLiesFlat) {
  const double step = 0.01 * 1e-3;                     // m, one period's travel at 10 mm/s
  const double turn = 1.5 * std::numbers::pi / 180.0;  // rad
  // Without the arm, or without a turn, lost_distance from the contact point.
  EXPECT_NEAR(travel_to_contact_lost(0.0, Vec3::UnitZ(), turn), 0.0089, step + 1e-9);
  EXPECT_NEAR(travel_to_contact_lost(0.019, Vec3::UnitZ(), 0.0), 0.0089, step + 1e-9);
  // A 38 mm face turned 1.5 deg about z met the wall by its end 19 mm sin(1.5 deg) = 0.497 mm
  // short of where the flat face does: that much further.
  EXPECT_NEAR(travel_to_contact_lost(0.019, Vec3::UnitZ(), turn), 0.0089 + 0.019 * std::sin(turn),
              step + 1e-9);
  EXPECT_NEAR(travel_to_contact_lost(0.019, Vec3::UnitZ(), -turn), 0.0089 + 0.019 * std::sin(turn),
              step + 1e-9);  // either way
  // A turn about another axis is not the one that lays this face flat.
  EXPECT_NEAR(travel_to_contact_lost(0.019, Vec3::UnitX(), turn), 0.0089, step + 1e-9);
}

// The turn's measure runs in the control cycle: contact, the turn and contact_lost allocate
// nothing.
TEST(GuardedMove, AlignArmAllocatesNothing) {
  std::size_t allocations = 1;
  travel_to_contact_lost(0.019, Vec3::UnitZ(), 0.03, &allocations);
  EXPECT_EQ(allocations, 0u);
}

TEST(GuardedMove, RefusesAnAlignArmWithoutAnAxis) {
  GuardedMove::Params p;
  p.align_arm = 0.01;
  p.align_axis = Vec3::Zero();
  EXPECT_THROW(GuardedMove{p}, ParamError);
  p.align_arm = 0.0;
  EXPECT_NO_THROW(GuardedMove{p});
}

}  // namespace
}  // namespace smp
