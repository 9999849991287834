#include "smp/sim/world_plausibility.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "smp/sim/mjcf.h"

namespace smp::sim {
namespace {

using Q = Quantity;
constexpr double kTableHalfSize = 1.0;    // m, the table plane's half size (mjcf.cc)
constexpr double kStepsPerPeriod = 10.0;  // the least physics steps per spring period
constexpr double kMassRatio = 1e3;        // beyond it MuJoCo finds the inertia near singular
constexpr double kNoiseTrips = 3.0;       // max_force within this many noise sigmas trips

std::string v(double x, Q q) { return format_value(x, q); }

// The xy half-extent (m) of the fixture's shapes about the hole's axis.
double fixture_reach(const geometry::PartGeometry& g) {
  double r = 0.0;
  for (const geometry::Shape& s : g.fixture)
    r = std::max(r, s.position.head<2>().norm() + s.half_size.head<2>().norm());
  return r;
}

}  // namespace

double converged_timestep(geometry::PartKind kind) noexcept {
  // The study: 0.25 ms for the D-subs (DE-9, DB-25), the round peg and the hex shaft (their
  // impact force falls with the step: the contacts' time constant is 2 steps); the square peg
  // the same at 0.5 ms as at 0.125 ms, in its goal and physics-drawn sweeps.
  return kind == geometry::PartKind::kRectPeg ? 0.5e-3 : 0.25e-3;
}

std::vector<config::FieldProblem> world_plausibility_problems(const WorldConfig& c) {
  std::vector<config::FieldProblem> out;
  if (c.physics.timestep > converged_timestep(c.part.kind) * (1.0 + 1e-9)) {
    out.push_back(
        {"physics.timestep",
         fmt::format("physics.timestep = {} is coarser than the {} at which the timestep study "
                     "found this part's results the same as at 0.125 ms (docs/results.md, "
                     "\"Which timestep\"): goal times and peak forces shift (a 1 ms step made "
                     "the fast DE-9's p95 goal time 2.49 s, not 2.99 s)",
                     v(c.physics.timestep, Q::kTime),
                     v(converged_timestep(c.part.kind), Q::kTime))});
  }
  const double m = c.part.mass;
  const double weight = m * c.physics.gravity;  // N
  if (c.grasp.kind == GraspKind::kCompliant) {
    if (weight > c.grasp.slip_force) {
      out.push_back(
          {"part.mass",
           fmt::format("part.mass = {} weighs {}, more than grasp.slip_force = {}: the "
                       "part will slide out of the jaws under its own weight",
                       v(m, Q::kMass), v(weight, Q::kForce), v(c.grasp.slip_force, Q::kForce))});
    }
    // The slide springs' period against the physics step: fewer than ~10 steps per period and
    // the explicit integration rings or diverges.
    const double period = 2.0 * kPi * std::sqrt(m / c.grasp.linear_stiffness);  // s
    if (period < kStepsPerPeriod * c.physics.timestep) {
      out.push_back(
          {"part.mass",
           fmt::format("part.mass = {} on grasp.linear_stiffness = {} swings with a "
                       "period of {}, fewer than {:g} physics steps of {}: the grasp "
                       "will ring or diverge (a heavier part, softer springs or a "
                       "shorter step)",
                       v(m, Q::kMass), v(c.grasp.linear_stiffness, Q::kLinearStiffness),
                       v(period, Q::kTime), kStepsPerPeriod, v(c.physics.timestep, Q::kTime))});
    }
  }
  const double heaviest = std::max({m, c.grasp.gripper_mass, c.servo.flange_mass});
  const double lightest = std::min({m, c.grasp.gripper_mass, c.servo.flange_mass});
  if (heaviest > kMassRatio * lightest) {
    out.push_back(
        {"part.mass", fmt::format("the part ({}), the gripper ({}) and the flange ({}) differ by "
                                  "more than {:g} times: MuJoCo's inertia matrix will be near "
                                  "singular",
                                  v(m, Q::kMass), v(c.grasp.gripper_mass, Q::kMass),
                                  v(c.servo.flange_mass, Q::kMass), kMassRatio)});
  }
  const geometry::Vec2 start =
      geometry::Vec2(c.receptacle.x, c.receptacle.y) + c.start.position.head<2>() +
      c.start.position_error.head<2>();  // m, task x, y: from the table's centre
  if (!(start.cwiseAbs().maxCoeff() <= kTableHalfSize)) {
    out.push_back({"start.position_error",
                   fmt::format("the tool starts at x, y = [{:.4g}, {:.4g}] m, beyond the table's "
                               "edge ({:g} m from its centre)",
                               start.x(), start.y(), kTableHalfSize)});
  } else {
    try {  // the geometry is checked elsewhere; only a fitting one has a reach
      const double reach = fixture_reach(make_part_geometry(c));
      const double error = c.start.position_error.head<2>().norm();
      if (error > reach) {
        out.push_back({"start.position_error",
                       fmt::format("start.position_error moves the tool {} sideways, more than "
                                   "the receptacle's own reach ({}): the part starts where its "
                                   "hole is not",
                                   v(error, Q::kLength), v(reach, Q::kLength))});
      }
    } catch (const std::invalid_argument&) {
    }
  }
  const double noise = c.sensor.noise_std.head<3>().norm();  // N
  if (kNoiseTrips * noise > c.supervisor.max_force) {
    out.push_back(
        {"sensor.noise_std",
         fmt::format("the force noise ({} standard deviation) is within {:g} of it of "
                     "supervisor.max_force = {}: the supervisor will stop on noise",
                     v(noise, Q::kForce), kNoiseTrips, v(c.supervisor.max_force, Q::kForce))});
  }
  // One physics step at the servo's top speed against the fixture's walls: past half a wall the
  // part can tunnel through it.
  const double step = c.servo.max_linear_velocity * c.physics.timestep;  // m
  if (step > 0.5 * c.part.wall_thickness) {
    out.push_back({"servo.max_linear_velocity",
                   fmt::format("servo.max_linear_velocity = {} moves {} in one physics step, "
                               "more than half of part.wall_thickness = {}: the part can pass "
                               "through a wall",
                               v(c.servo.max_linear_velocity, Q::kVelocity), v(step, Q::kLength),
                               v(c.part.wall_thickness, Q::kLength))});
  }
  return out;
}

}  // namespace smp::sim
