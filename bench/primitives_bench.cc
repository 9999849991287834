// Step cost of each primitive (mean from Google Benchmark, p99 and max from a timed pass), and
// the correlation's cost against its window length: BM_Correlation/N must stay flat (O(1)),
// next to BM_CorrelationDirect/N, eq. (2) re-evaluated over the window, which grows with N.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "smp/primitives/accommodation.h"
#include "smp/primitives/correlation.h"
#include "smp/primitives/dither.h"
#include "smp/primitives/gravity_compensation.h"
#include "smp/primitives/guarded_move.h"
#include "smp/primitives/hole_centering.h"
#include "smp/primitives/low_pass.h"
#include "smp/primitives/spiral_search.h"
#include "smp/primitives/sweep.h"
#include "smp/primitives/tare.h"
#include "smp/primitives/threshold.h"
#include "smp/primitives/velocity.h"
#include "step_timing.h"

namespace smp {
namespace {

// A bus that changes every cycle, so no step can be folded away.
struct Bus {
  Signals s;
  Wrench raw;
  int k = 0;
  void advance() {
    const double x = 1e-3 * (k++ % 1000);
    s.t += s.dt;
    s.wrench = Wrench(Vec3(0.3 * x, -0.2 * x, 1.0 + x), Vec3(0.01 * x, 0, -0.01 * x));
    raw = s.wrench;
    s.task_T_tool.position.z() = -1e-3 * x;
    s.v_ref_prev = Twist(Vec3(0.004 * std::sin(6.28 * x), 0, 0), Vec3::Zero());
  }
};

template <class Make>
void step_benchmark(benchmark::State& state, Make make) {
  Bus bus;
  Dither dither({.linear_amplitude = Vec3(0.004, 0, 0), .frequency = 1});
  std::unique_ptr<Primitive> p = make(bus, dither);
  dither.reset(bus.s);
  p->reset(bus.s);
  auto step = [&] {
    bus.advance();
    dither.step(bus.s);
    p->step(bus.s);
    benchmark::DoNotOptimize(p->output());
  };
  for (auto _ : state) step();
  state.SetItemsProcessed(state.iterations());
  bench::report_worst_case(state, step);
}

#define SMP_STEP_BENCHMARK(Name, ...) \
  void BM_##Name(benchmark::State& state) { step_benchmark(state, __VA_ARGS__); } \
  BENCHMARK(BM_##Name)

SMP_STEP_BENCHMARK(Velocity, [](Bus&, Dither&) {
  return std::make_unique<Velocity>(Velocity::Params{.linear = Vec3(0, 0, -0.01), .frame = Frame::kTask});
});
SMP_STEP_BENCHMARK(Dither, [](Bus&, Dither&) {
  return std::make_unique<Dither>(Dither::Params{.angular_amplitude = Vec3(0, 0, 0.05), .frequency = 1.3});
});
SMP_STEP_BENCHMARK(GuardedMove, [](Bus&, Dither&) {
  GuardedMove::Params p;
  p.max_force = 2000;
  p.max_distance = 2;
  return std::make_unique<GuardedMove>(p);
});
SMP_STEP_BENCHMARK(Sweep, [](Bus&, Dither&) {
  Sweep::Params p;
  p.linear_amplitude = Vec3(0.004, 0, 0);
  p.angular_amplitude = Vec3(0.05, 0, 0);
  p.max_force = 2000;
  p.max_distance = 2;
  return std::make_unique<Sweep>(p);
});
SMP_STEP_BENCHMARK(Accommodation, [](Bus&, Dither&) {
  return std::make_unique<Accommodation>(Accommodation::Params{
      .matrix = Accommodation::diagonal(Vec3::Constant(1e-3), Vec3::Constant(1e-2)),
      .frame = Frame::kTask, .point = Vec3(0, 0, -0.05)});
});
SMP_STEP_BENCHMARK(HoleCentering, [](Bus& b, Dither& d) {
  return std::make_unique<HoleCentering>(HoleCentering::Params{}, d, b.s);
});
SMP_STEP_BENCHMARK(SpiralSearch, [](Bus&, Dither&) {
  return std::make_unique<SpiralSearch>(SpiralSearch::Params{.max_radius = 0.5});
});
SMP_STEP_BENCHMARK(ForceLimit, [](Bus&, Dither&) {
  return std::make_unique<ForceLimit>(ForceLimit::Params{.limit = 1e3});
});
SMP_STEP_BENCHMARK(DistanceLimit, [](Bus&, Dither&) {
  return std::make_unique<DistanceLimit>(DistanceLimit::Params{.limit = 2});
});
SMP_STEP_BENCHMARK(RotationLimit, [](Bus&, Dither&) {
  return std::make_unique<RotationLimit>(RotationLimit::Params{.limit = 3, .axes = Vec3(1, 1, 0)});
});
SMP_STEP_BENCHMARK(Tare, [](Bus& b, Dither&) { return std::make_unique<Tare>(Tare::Params{}, b.raw); });
SMP_STEP_BENCHMARK(GravityCompensation, [](Bus& b, Dither&) {
  return std::make_unique<GravityCompensation>(GravityCompensation::Params{.mass = 0.3, .center_of_mass = Vec3(0, 0, 0.04)}, b.raw);
});
SMP_STEP_BENCHMARK(LowPass, [](Bus& b, Dither&) {
  return std::make_unique<LowPass>(LowPass::Params{.cutoff = 30}, b.raw);
});

// The correlation primitive with a window of N samples: a dither of period N * dt.
void BM_Correlation(benchmark::State& state) {
  const auto n = static_cast<double>(state.range(0));
  Bus bus;
  Dither dither({.linear_amplitude = Vec3(0.004, 0, 0), .frequency = 1.0 / (n * bus.s.dt)});
  Correlation corr({}, dither, bus.s);
  dither.reset(bus.s);
  corr.reset(bus.s);
  auto step = [&] {
    bus.advance();
    dither.step(bus.s);
    corr.step(bus.s);
    benchmark::DoNotOptimize(corr.output());
  };
  for (int i = 0; i < 2 * state.range(0); ++i) step();  // a full window, then time the steps
  for (auto _ : state) step();
  state.SetItemsProcessed(state.iterations());
  state.counters["window"] = static_cast<double>(corr.window());
  bench::report_worst_case(state, step);
}
BENCHMARK(BM_Correlation)->RangeMultiplier(4)->Range(64, 65536);

// The same value by direct evaluation of eq. (2) over the window at every sample.
void BM_CorrelationDirect(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<double> f(n), g(n);
  std::size_t head = 0;
  double k = 0;
  for (auto _ : state) {
    k += 1;
    f[head] = std::sin(k * 2 * std::numbers::pi / static_cast<double>(n));
    g[head] = f[head] * 0.9;
    head = (head + 1) % n;
    double fg = 0, af = 0, ag = 0;
    for (std::size_t i = 0; i < n; ++i) {
      fg += f[i] * g[i];
      af += std::abs(f[i]);
      ag += std::abs(g[i]);
    }
    benchmark::DoNotOptimize(static_cast<double>(n) * fg / (af * ag));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CorrelationDirect)->RangeMultiplier(4)->Range(64, 4096);

}  // namespace
}  // namespace smp
