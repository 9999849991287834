// Issue 6's fault campaign for the supervisor, on the DE-9 skill in its cell
// (skills/dconnector_9pin.yaml, worlds/dconnector_9pin.yaml, the world file's supervisor limits):
//   - a few full live runs (seeds 1..R) with the supervisor in the loop, recorded cycle by cycle;
//   - >= 1,000,000 normal cycles replayed on that recorded physics, each replay sensed again
//     through a fresh Lord-class sensor model (new noise and quantization): no trip, no hold;
//   - >= 10,000 random injections (NaN, +-Inf in any channel, dropouts, frozen readings, spikes,
//     step and ramp biases) at random cycles of the recorded runs, each replayed from the start
//     with the skill, the sensing chain and the supervisor running for real: no non-finite
//     command written, NaN caught in its cycle, stale data held within 20 ms, every force or
//     torque limit passed stopped within 2 cycles, no trip without a cause;
//   - injections on the live cell (the live path), and force stops on the live cell with a
//     force limit the insertion crosses: the peak sensed force after the stop within 10%.
// The figures are printed ("[ campaign ] ...") and recorded as test properties. Counts scale
// with SMP_CAMPAIGN_SCALE (default 1; 0.03 in unoptimized builds, the sanitizer CI build).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>

#include "recorded_sensing.h"
#include "smp/control/lockstep.h"
#include "support/fault_injector.h"
#include "smp/sim/world_file.h"
#include "smp/skill/loader.h"

namespace smp::sim {
namespace {

constexpr double kDt = 1e-3;  // s

double campaign_scale() {
  if (const char* s = std::getenv("SMP_CAMPAIGN_SCALE")) return std::atof(s);
#ifdef NDEBUG
  return 1.0;
#else
  return 0.03;  // Debug + ASan runs a cycle ~40x slower: 300 injections, 30,000 normal cycles
#endif
}
std::int64_t scaled(std::int64_t n) {
  return std::max<std::int64_t>(1, std::llround(static_cast<double>(n) * campaign_scale()));
}

const skill::SkillDefinition& skill_definition() {
  static const skill::SkillDefinition def = [] {
    skill::SkillLoad r =
        skill::load_skill_file(std::string(SMP_SOURCE_DIR) + "/skills/dconnector_9pin.yaml");
    if (!r.skill) throw std::runtime_error(r.diagnostics.text());
    return std::move(*r.skill);
  }();
  return def;
}

const WorldConfig& world() {
  static const WorldConfig w = [] {
    WorldLoad r = load_world_file(std::string(SMP_SOURCE_DIR) + "/worlds/dconnector_9pin.yaml");
    if (!r.world) throw std::runtime_error(r.diagnostics.text());
    return *r.world;
  }();
  return w;
}

// A control cycle of the DE-9 skill on any robot.
struct Stack {
  Stack(SimulatedRobot& robot, const SupervisorLimits& limits)
      : sensing(skill_definition().sensing),
        skill(skill_definition()),
        cycle(robot, sensing, skill, 2.0, limits) {}
  skill::SensingChain sensing;
  skill::SkillMachine skill;
  ControlCycle cycle;
};

void report(const char* key, double value) {
  ::testing::Test::RecordProperty(key, std::to_string(value));
  std::printf("[ campaign ] %-44s %g\n", key, value);
}

class SupervisorCampaign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    recordings_ = new std::vector<test::Recording>();
    const int runs = static_cast<int>(std::max<std::int64_t>(2, scaled(4)));
    for (int i = 0; i < runs; ++i) {
      WorldConfig w = world();
      w.seed = static_cast<std::uint64_t>(i + 1);
      Cell cell(w);
      test::Recording& r = recordings_->emplace_back();
      r.seed = w.seed;
      test::RecordingRobot robot(cell, r, 40000);
      Stack s(robot, w.supervisor);
      run_lockstep(s.cycle, robot, 35.0,
                   [&](const ControlCycle& c) { live_holds_ += c.supervisor().holding(); });
      live_cycles_ += s.cycle.cycles();
      live_faults_ += s.cycle.supervisor().faulted();
    }
  }
  static void TearDownTestSuite() {
    delete recordings_;
    recordings_ = nullptr;
  }
  static std::vector<test::Recording>* recordings_;
  static std::int64_t live_cycles_, live_faults_, live_holds_;
};
std::vector<test::Recording>* SupervisorCampaign::recordings_ = nullptr;
std::int64_t SupervisorCampaign::live_cycles_ = 0;
std::int64_t SupervisorCampaign::live_faults_ = 0;
std::int64_t SupervisorCampaign::live_holds_ = 0;

// What one injected run showed.
struct Outcome {
  std::int64_t started = -1;     // cycle the injection first changed a reading
  std::int64_t stopped = -1;     // first cycle from then on holding or faulted
  std::int64_t over_limit = -1;  // first cycle the conditioned force/torque passed its limit
  FaultRecord fault;
  bool faulted = false;
  std::int64_t non_finite_commands = 0;
  std::int64_t commands = 0;
};

// Runs `robot` (an injector over a world) from the start until the cycle ends, `horizon`
// cycles after the injection's start, or the world's end (a recording's length).
Outcome run_injected(FaultInjector& robot, const Injection& j, const SupervisorLimits& limits,
                     std::int64_t horizon,
                     std::int64_t end = std::numeric_limits<std::int64_t>::max()) {
  robot.add(j);
  Stack s(robot, limits);
  Outcome o;
  while (!s.cycle.ended() && robot.cycle() < std::min(j.start + horizon, end)) {
    const std::int64_t k = robot.cycle();
    s.cycle.step();
    const Supervisor& sup = s.cycle.supervisor();
    const Wrench& w = s.skill.bus().wrench;
    if (o.over_limit < 0 &&
        (w.force().norm() > limits.max_force || w.torque().norm() > limits.max_torque))
      o.over_limit = k;
    if (o.stopped < 0 && k >= j.start && (sup.holding() || sup.faulted())) o.stopped = k;
    robot.advance(kDt);
  }
  o.started = robot.injections()[0].started_cycle;
  o.faulted = s.cycle.supervisor().faulted();
  o.fault = s.cycle.supervisor().fault();
  o.non_finite_commands = robot.non_finite_commands();
  o.commands = robot.commands();
  return o;
}

// Tallies over a set of injections, and the checks every one must pass.
struct Tally {
  std::int64_t injections = 0, commands = 0, non_finite_commands = 0;
  std::int64_t per_kind[static_cast<int>(InjectionKind::kCount)] = {};
  std::int64_t non_finite = 0, non_finite_same_cycle = 0;
  std::int64_t stale = 0, stale_max_latency = 0, frozen = 0, frozen_max_latency = 0;
  std::int64_t limit_passed = 0, limit_max_latency = 0, untouched = 0;

  void add(const Injection& j, const Outcome& o) {
    SCOPED_TRACE(::testing::Message()
                 << injection_name(j.kind) << " on " << injection_channel_name(j.channel)
                 << " at cycle " << j.start << " for " << j.duration << ", magnitude "
                 << j.magnitude);
    ++injections;
    ++per_kind[static_cast<int>(j.kind)];
    commands += o.commands;
    non_finite_commands += o.non_finite_commands;
    EXPECT_EQ(o.non_finite_commands, 0);
    if (o.started < 0) {  // the run ended before it (the skill's own stop)
      ++untouched;
      return;
    }
    switch (j.kind) {
      case InjectionKind::kNaN:
      case InjectionKind::kPosInf:
      case InjectionKind::kNegInf:
        ++non_finite;
        EXPECT_TRUE(o.faulted);
        EXPECT_EQ(o.fault.kind, FaultKind::kNonFiniteSensing);
        EXPECT_EQ(o.fault.cycle, o.started);
        non_finite_same_cycle += o.faulted && o.fault.cycle == o.started;
        break;
      case InjectionKind::kDropout:
        ++stale;
        EXPECT_EQ(o.fault.kind, FaultKind::kStaleSensor);
        ASSERT_GE(o.stopped, o.started);
        EXPECT_LE(o.stopped - o.started, 20);  // cycles of 1 ms
        stale_max_latency = std::max(stale_max_latency, o.stopped - o.started);
        break;
      case InjectionKind::kFrozen:
        ++frozen;
        EXPECT_EQ(o.fault.kind, FaultKind::kFrozenSensor);
        ASSERT_GE(o.stopped, o.started);
        EXPECT_LE(o.stopped - o.started, 20);
        frozen_max_latency = std::max(frozen_max_latency, o.stopped - o.started);
        break;
      default:  // spikes and biases: a stop exactly when a limit is passed, no trip otherwise
        if (o.over_limit >= 0) {
          ++limit_passed;
          EXPECT_TRUE(o.faulted);
          EXPECT_TRUE(o.fault.kind == FaultKind::kForceLimit ||
                      o.fault.kind == FaultKind::kTorqueLimit);
          EXPECT_LE(o.fault.cycle - o.over_limit, 2);
          limit_max_latency = std::max(limit_max_latency, o.fault.cycle - o.over_limit);
        } else {
          EXPECT_FALSE(o.faulted) << fault_name(o.fault.kind);
        }
    }
  }
  void print(const std::string& p) const {
    report((p + "injections").c_str(), static_cast<double>(injections));
    for (int k = 0; k < static_cast<int>(InjectionKind::kCount); ++k)
      report((p + "  of kind " + injection_name(static_cast<InjectionKind>(k))).c_str(),
             static_cast<double>(per_kind[k]));
    report((p + "ended before the injection").c_str(), static_cast<double>(untouched));
    report((p + "commands written").c_str(), static_cast<double>(commands));
    report((p + "non-finite commands written").c_str(), static_cast<double>(non_finite_commands));
    report((p + "non-finite caught in their cycle").c_str(),
           static_cast<double>(non_finite_same_cycle));
    report((p + "non-finite injected").c_str(), static_cast<double>(non_finite));
    report((p + "dropouts: max cycles to hold").c_str(), static_cast<double>(stale_max_latency));
    report((p + "frozen: max cycles to stop").c_str(), static_cast<double>(frozen_max_latency));
    report((p + "spike/bias passing a limit").c_str(), static_cast<double>(limit_passed));
    report((p + "  max cycles from limit to stop").c_str(), static_cast<double>(limit_max_latency));
  }
};

TEST_F(SupervisorCampaign, LiveRunsDoNotTrip) {
  report("live runs", static_cast<double>(recordings_->size()));
  report("live cycles", static_cast<double>(live_cycles_));
  EXPECT_EQ(live_faults_, 0);
  EXPECT_EQ(live_holds_, 0);
}

TEST_F(SupervisorCampaign, AMillionNormalCyclesDoNotTrip) {
  const std::int64_t target = scaled(1000000);
  std::int64_t cycles = 0, faults = 0, holds = 0, replays = 0;
  for (std::uint64_t seed = 1000; cycles < target; ++seed) {
    for (const test::Recording& r : *recordings_) {
      test::ReplayRobot robot(r, world().sensor, seed * 7919 + r.seed);
      Stack s(robot, world().supervisor);
      while (!s.cycle.ended() && !robot.exhausted()) {
        s.cycle.step();
        holds += s.cycle.supervisor().holding();
        robot.advance(kDt);
      }
      cycles += s.cycle.cycles();
      if (s.cycle.supervisor().faulted()) {
        ++faults;
        ADD_FAILURE() << "false trip: " << fault_name(s.cycle.supervisor().fault().kind)
                      << " at cycle " << s.cycle.supervisor().fault().cycle << ", sensor seed "
                      << seed;
      }
      ++replays;
    }
  }
  report("normal replayed cycles", static_cast<double>(cycles));
  report("normal replays (sensor seeds x recordings)", static_cast<double>(replays));
  report("false trips", static_cast<double>(faults));
  report("hold cycles", static_cast<double>(holds));
  EXPECT_GE(cycles, target);
  EXPECT_EQ(holds, 0);
}

TEST_F(SupervisorCampaign, RandomInjectionsOnRecordedSensing) {
  const std::int64_t n = scaled(10000);
  const SupervisorLimits& limits = world().supervisor;
  Tally tally;
  for (std::int64_t i = 0; i < n; ++i) {
    const test::Recording& r = (*recordings_)[static_cast<std::size_t>(i) % recordings_->size()];
    const auto last = static_cast<std::int64_t>(r.states.size()) - 400;
    const Injection j = FaultInjector::random(static_cast<std::uint64_t>(i + 1), 20, last, 40.0);
    test::ReplayRobot replay(r);
    FaultInjector robot(replay);
    tally.add(j, run_injected(robot, j, limits, j.kind == InjectionKind::kRampBias ? 2000 : 300,
                              static_cast<std::int64_t>(r.states.size())));
    if (HasFailure()) break;
  }
  tally.print("recorded: ");
  EXPECT_EQ(tally.injections, n);
  EXPECT_EQ(tally.non_finite_commands, 0);
  EXPECT_EQ(tally.non_finite_same_cycle, tally.non_finite);
  EXPECT_GT(tally.non_finite, n / 4);  // every kind got its share
  EXPECT_GT(tally.limit_passed, 0);    // and some biases did pass a limit
}

TEST_F(SupervisorCampaign, RandomInjectionsOnTheLiveCell) {
  const std::int64_t n = scaled(60);
  Tally tally;
  for (std::int64_t i = 0; i < n; ++i) {
    WorldConfig w = world();
    w.seed = static_cast<std::uint64_t>(100 + i);
    Cell cell(w);
    FaultInjector robot(cell);
    const Injection j =
        FaultInjector::random(static_cast<std::uint64_t>(50000 + i), 20, 3000, 40.0);
    tally.add(j, run_injected(robot, j, w.supervisor, 300));
    EXPECT_TRUE(cell.finite());
  }
  tally.print("live: ");
  EXPECT_EQ(tally.non_finite_commands, 0);
  EXPECT_EQ(tally.non_finite_same_cycle, tally.non_finite);
}

// A force limit the insertion crosses (the limits are crossed while the light push lands on the
// receptacle's mouth, at about 0.12 N per ms): the stop comes in the cycle the conditioned force
// passes it, and the peak after it stays within 10%. A plain zero command let the peak go 8-27 %
// over at 4-7 N (the 50 Hz low-pass and the 500 Hz sensor see the force 3-5 ms late, and the
// soft servo and grasp coast); the stop therefore backs off along the force (20 mm/s for 20 ms,
// SupervisorLimits::retreat_*): measured 3.6-9.6 % over.
TEST_F(SupervisorCampaign, ForceStopsOnTheLiveCell) {
  double worst_overshoot = -1.0, worst_raw_overshoot = -1.0;
  std::int64_t stops = 0, worst_latency = 0;
  for (const double limit : {4.0, 5.0, 6.0, 7.0}) {
    for (const std::uint64_t seed : {1u, 2u}) {
      if (campaign_scale() < 1.0 && seed > 1) continue;
      SCOPED_TRACE(::testing::Message() << "limit " << limit << " N, seed " << seed);
      WorldConfig w = world();
      w.seed = seed;
      w.supervisor.max_force = limit;
      Cell cell(w);
      Stack s(cell, w.supervisor);
      std::int64_t over = -1, after = 0;
      double peak = 0.0, raw_peak = 0.0;
      Wrench tare_offset;  // raw minus conditioned, before the stop: bias and weight
      while (s.cycle.time() < 35.0 && after < 300) {
        const std::int64_t k = s.cycle.cycles();
        s.cycle.step();
        const double f = s.skill.bus().wrench.force().norm();
        if (over < 0 && f > limit) over = k;
        if (s.cycle.supervisor().faulted()) {
          peak = std::max(peak, f);
          raw_peak = std::max(
              raw_peak,
              Vec3(s.cycle.robot_state().wrench.wrench.force() - tare_offset.force()).norm());
          ++after;
        } else if (s.cycle.phase() == CyclePhase::kRunning) {
          tare_offset.vector =
              s.cycle.robot_state().wrench.wrench.vector - s.skill.bus().wrench.vector;
        }
        if (s.cycle.phase() == CyclePhase::kFinished) break;
        cell.advance(kDt);
      }
      ASSERT_TRUE(s.cycle.supervisor().faulted()) << "the run never passed the limit";
      const FaultRecord& fault = s.cycle.supervisor().fault();
      EXPECT_EQ(fault.kind, FaultKind::kForceLimit);
      EXPECT_LE(fault.cycle - over, 2);
      EXPECT_LE(peak, 1.1 * limit);
      ++stops;
      worst_latency = std::max(worst_latency, fault.cycle - over);
      worst_overshoot = std::max(worst_overshoot, peak / limit - 1.0);
      worst_raw_overshoot = std::max(worst_raw_overshoot, raw_peak / limit - 1.0);
      std::printf(
          "[ campaign ] force stop at %.1f N, seed %d: tripped at %.3f s (%.3f N), peak %.3f N "
          "(%+.1f%%), unfiltered peak %.3f N\n",
          limit, static_cast<int>(seed), fault.t, fault.value, peak, 100.0 * (peak / limit - 1.0),
          raw_peak);
    }
  }
  report("force stops (live)", static_cast<double>(stops));
  report("force stop: max cycles from limit to stop", static_cast<double>(worst_latency));
  report("force stop: max peak above the limit, %", 100.0 * worst_overshoot);
  report("force stop: max unfiltered peak above, %", 100.0 * worst_raw_overshoot);
}

}  // namespace
}  // namespace smp::sim
