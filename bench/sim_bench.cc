// The simulated cell's speed, DE-9 cell, compliant grasp, typical (Lord 15/50 class) sensor,
// 0.25 ms physics step, 1 ms cycle. Each benchmark runs a scripted motion with contact and
// reports, measured in the same run:
//   rtf           simulated seconds per wall second of the whole loop (goal: 20 or more)
//   overhead_pct  the cell's own share of read/write/advance, all but MuJoCo's step functions
//                 (goal: 10 or less); the sensor's wrench (mj_rnePostConstraint, once per
//                 sample) counts as the cell's
//   contact_pct   share of control cycles with the plug in contact
//   us_per_step   wall time per physics step inside MuJoCo's step functions
//   seated        1 if the plug ended seated (ground truth)
//
// BM_SimRealTimeFactor/dconnector_9pin: the paper's strategy (section 3.2), scripted on the
//   robot's own pose: from beside the receptacle onto its long edge, up along it, over the
//   cavity, then down into it with a twist dither, and a hold on the floor.
// BM_SimRealTimeFactor/dconnector_9pin_puma560: the same with the PUMA 560 arm (robot: puma560).
// BM_SimRealTimeFactor/dconnector_9pin_slide_on_wall_top: the costliest contact seen, pressing
//   (~10 N) and sliding back and forth on the 1 mm wide top of the wide wall.
// BM_SimRealTimeFactor/straight_in/<part>: each part kind (docs/parts.md) the same way, straight
//   down 0.3 mm off the hole's axis onto its chamfer (the D's mouth), in, and held on the floor.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "smp/sim/cell.h"

namespace smp::sim {
namespace {

using Clock = std::chrono::steady_clock;
using Script = Twist (*)(const RobotState&);

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Tool frame = task axes here: the scripts keep the tool upright (the dither's turn is small).
Twist paper_strategy(const RobotState& s) {
  const double t = s.t, y = s.task_T_tool.position.y();
  const double centre = std::clamp(-20.0 * y, -0.01, 0.01);               // m/s, toward y = 0
  if (t < 0.4) return Twist(Vec3(0, -0.005, 0), Vec3::Zero());            // onto the long edge
  if (t < 1.2) return Twist(Vec3(0, -0.0003, 0.005), Vec3::Zero());       // up along it, pushing
  if (t < 2.1) return Twist(Vec3(0, centre, 0), Vec3::Zero());            // over the cavity
  const double twist = 0.3 * std::sin(2.0 * std::numbers::pi * 3.0 * t);  // rad/s
  if (t < 3.6) return Twist(Vec3(0, centre, -0.005), Vec3(0, 0, twist));  // in
  return Twist::Zero();                                                   // hold on the floor
}

Twist slide_on_wall_top(const RobotState& s) {
  const double t = s.t;
  if (t < 0.5) return Twist(Vec3(0, 0, -0.005), Vec3::Zero());  // 2 mm to contact, then ~10 N
  if (t < 2.5) {
    const double sign = static_cast<int>((t - 0.5) / 0.5) % 2 == 0 ? 1.0 : -1.0;
    return Twist(Vec3(0.01 * sign, 0, 0), Vec3::Zero());  // +-5 mm along the wall's top
  }
  return Twist(Vec3(0, 0, 0.01), Vec3::Zero());  // up and off
}

void run_cell(benchmark::State& state, WorldConfig c, Script script, double run) {
  double simulated = 0.0, loop = 0.0, cell_calls = 0.0, mujoco = 0.0;
  std::int64_t cycles = 0, in_contact = 0, steps = 0;
  bool seated = true;
  for (auto _ : state) {
    state.PauseTiming();
    Cell cell(c);
    cell.set_profiling(true);
    RobotState s;
    state.ResumeTiming();
    const auto begin = Clock::now();
    const int n = static_cast<int>(run / c.physics.control_period + 0.5);
    for (int k = 0; k < n; ++k) {
      const auto a = Clock::now();
      cell.read(s);
      cell.write(script(s));
      cell.advance(c.physics.control_period);
      cell_calls += seconds(Clock::now() - a);
      in_contact += cell.contacts() > 0;
    }
    loop += seconds(Clock::now() - begin);
    simulated += cell.time();
    mujoco += cell.profile().mujoco_seconds;
    steps += cell.profile().steps;
    cycles += n;
    seated = seated && cell.seated();
    benchmark::DoNotOptimize(s);
  }
  state.counters["rtf"] = simulated / loop;
  state.counters["overhead_pct"] = 100.0 * (cell_calls - mujoco) / cell_calls;
  state.counters["contact_pct"] =
      100.0 * static_cast<double>(in_contact) / static_cast<double>(cycles);
  state.counters["us_per_step"] = 1e6 * mujoco / static_cast<double>(steps);
  state.counters["seated"] = seated ? 1.0 : 0.0;
}

// The DE-9 cell with the tool point at `start` (m, from the mating face's centre).
WorldConfig dconnector_9pin(const Vec3& start) {
  WorldConfig c;
  c.sensor = SensorConfig::lord_15_50_class();
  c.start.position = start;
  return c;
}

void BM_Paper(benchmark::State& state) {
  // Tip 3 mm below the mating face, 1.5 mm beside the wide wall.
  run_cell(state, dconnector_9pin(Vec3(0.0, 0.0105, -0.003)), paper_strategy, 4.0);
}
BENCHMARK(BM_Paper)
    ->Name("BM_SimRealTimeFactor/dconnector_9pin")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

// The same with the PUMA 560 arm moving the tool (robot: puma560): the resolved rate and the
// joint servos at every physics step, and the arm's six bodies in MuJoCo's dynamics.
void BM_PaperArm(benchmark::State& state) {
  WorldConfig c = dconnector_9pin(Vec3(0.0, 0.0105, -0.003));
  c.robot = RobotKind::kPuma560;
  run_cell(state, c, paper_strategy, 4.0);
}
BENCHMARK(BM_PaperArm)
    ->Name("BM_SimRealTimeFactor/dconnector_9pin_puma560")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

void BM_SlideOnWallTop(benchmark::State& state) {
  run_cell(state, dconnector_9pin(Vec3(0.0, 0.00455, 0.002)), slide_on_wall_top,
           3.0);  // 2 mm above the top
}
BENCHMARK(BM_SlideOnWallTop)
    ->Name("BM_SimRealTimeFactor/dconnector_9pin_slide_on_wall_top")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

// Straight down from 2 mm above the mating face, on the hole's axis and 0.3 mm off it (onto the
// chamfer, or the D's mouth), at 5 mm/s for 3 s (past seated: the grasp springs press the part
// on the floor), then a hold: every part kind in the same scripted motion.
Twist straight_in(const RobotState& s) {
  return s.t < 3.0 ? Twist(Vec3(0, 0, -0.005), Vec3::Zero()) : Twist::Zero();
}

WorldConfig part_cell(geometry::PartKind kind, double clearance) {
  WorldConfig c = dconnector_9pin(Vec3(0.0003, 0.0, 0.002));
  c.part.kind = kind;
  if (kind == geometry::PartKind::kRoundPeg) c.round_peg.clearance = clearance;
  if (kind == geometry::PartKind::kRectPeg) c.rect_peg.clearance = clearance;
  return c;
}

void BM_StraightIn(benchmark::State& state, WorldConfig c) { run_cell(state, c, straight_in, 3.5); }
BENCHMARK_CAPTURE(BM_StraightIn, dsub_E, part_cell(geometry::PartKind::kDsub, 0.2e-3))
    ->Name("BM_SimRealTimeFactor/straight_in/dsub_E")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_StraightIn, round_peg_0_05, part_cell(geometry::PartKind::kRoundPeg, 0.05e-3))
    ->Name("BM_SimRealTimeFactor/straight_in/round_peg_10mm_0.05mm")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_StraightIn, round_peg_0_02, part_cell(geometry::PartKind::kRoundPeg, 0.02e-3))
    ->Name("BM_SimRealTimeFactor/straight_in/round_peg_10mm_0.02mm")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_StraightIn, rect_peg_0_05, part_cell(geometry::PartKind::kRectPeg, 0.05e-3))
    ->Name("BM_SimRealTimeFactor/straight_in/rect_peg_10mm_0.05mm")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace smp::sim
