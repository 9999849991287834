#include "smp/identify/cell_replay.h"

#include "smp/sim/cell.h"

namespace smp::identify {

CellReplay replay_in_cell(const sim::WorldConfig& world, const IdentificationTrace& trace) {
  sim::Cell cell(world);
  CellReplay r;
  const std::size_t n = trace.rows();
  r.twist.resize(n), r.true_wrench.resize(n);
  RobotState state;
  for (std::size_t k = 0; k < n; ++k) {
    cell.read(state);
    r.twist[k] = state.twist;
    r.true_wrench[k] = cell.true_wrench();
    cell.write(trace.written[k]);
    // To the next row's time from the first (the last row: one period later), in whole physics
    // steps: a trace's jitter does not accumulate into the cell's clock. A row on a repeated
    // controller state (the same robot.t) is not advanced to: its write replaces this one.
    const double next = k + 1 < n ? trace.t[k + 1] - trace.t[0] : cell.time() + trace.period;
    if (next - cell.time() >= 0.5 * world.physics.timestep) cell.advance(next - cell.time());
  }
  return r;
}

}  // namespace smp::identify
