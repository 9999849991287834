// Builds against an installed smp and uses each of its libraries once: a dither of the core
// (smp::smp), the correlation column the figures would draw (smp::report), the simulated cell
// at its start (smp::sim), a Wilson interval (smp::montecarlo).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "smp/montecarlo/statistics.h"
#include "smp/primitives/dither.h"
#include "smp/report/figures.h"
#include "smp/sim/cell.h"
#include "smp/trace/trace_reader.h"

int main() {
  // phase = pi/2: the first step, at activation, is at the peak amplitude.
  const double amplitude = 0.01;  // m/s
  smp::Dither dither({.linear_amplitude = smp::Vec3(amplitude, 0, 0),
                      .frequency = 2.0,
                      .phase = std::numbers::pi / 2});
  smp::Signals signals;
  dither.reset(signals);
  dither.step(signals);
  const double vx = dither.output().twist.linear().x();
  std::printf("smp_consumer: %s vx = %.6f m/s (expected %.6f)\n",
              std::string(dither.info().type).c_str(), vx, amplitude);

  const smp::Trace trace = smp::parse_trace("t,state,mated.value\n0,a,1\n", "consumer.csv");
  const std::string column = smp::report::correlation_column(trace, {});
  std::printf("smp_consumer: correlation column '%s'\n", column.c_str());

  const smp::sim::Cell cell{smp::sim::WorldConfig{}};  // the default DE-9 cell, 10 mm above
  const double height = cell.truth().tip.z();          // m, the tip above the mating face
  std::printf("smp_consumer: the plug's tip %.4f m above the receptacle\n", height);

  const smp::montecarlo::Interval ci = smp::montecarlo::wilson_interval(500, 500);
  std::printf("smp_consumer: 500/500 has the 95 %% interval %.4f-%.4f\n", ci.low, ci.high);

  const bool ok = std::abs(vx - amplitude) < 1e-12 && column == "mated.value" && height > 0.005 && !cell.truth().seated &&
                  std::abs(ci.low - 0.99238) < 1e-4 && std::abs(ci.high - 1.0) < 1e-9;
  return ok ? 0 : 1;
}
