#include "smp/identify/servo_fit.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "smp/sim/arm_model.h"

namespace smp::identify {
namespace {

struct Segment {
  int axis = 0;
  std::size_t visit = 0;
  std::size_t first = 0, end = 0;  // rows of the window
};

// Every visit in which an axis's written twist changes (at its first row, from the row before,
// or within it) is a segment of that axis: the visit and tail_rows after it, when the trace goes
// on that long (a visit at its end, as a final state's, is left out).
std::vector<Segment> find_segments(const IdentificationTrace& tr, std::size_t tail_rows) {
  // A change is more than a millionth of the axis's largest written speed (not the rounding of
  // a sine's end).
  Vec6 largest = Vec6::Zero();
  for (const Twist& w : tr.written) largest = largest.cwiseMax(w.vector.cwiseAbs());
  std::vector<Segment> segments;
  for (std::size_t v = 0; v < tr.visits.size(); ++v) {
    const StateVisit& visit = tr.visits[v];
    for (int axis = 0; axis < 6; ++axis) {
      bool changes = false;
      for (std::size_t k = std::max<std::size_t>(visit.first, 1); k < visit.end && !changes; ++k)
        changes = std::abs(tr.written[k].vector[axis] - tr.written[k - 1].vector[axis]) >
                  1e-6 * largest[axis];
      if (changes && visit.end + tail_rows <= tr.rows())
        segments.push_back({axis, v, visit.first, visit.end + tail_rows});
    }
  }
  return segments;
}

// sum (measured - cell shifted by `shift` rows)^2 over the segment's window.
double sse(const IdentificationTrace& tr, const std::vector<Twist>& cell, const Segment& s,
           std::size_t shift) {
  double sum = 0.0;
  for (std::size_t k = s.first; k < s.end; ++k) {
    const double model = cell[k >= shift ? k - shift : 0].vector[s.axis];
    const double e = tr.measured[k].vector[s.axis] - model;
    sum += e * e;
  }
  return sum;
}

// The vertex of the parabola through (-1, a), (0, b), (1, c), within half a step of 0; 0 when
// the three do not curve upward.
double vertex(double a, double b, double c) {
  const double curvature = a - 2.0 * b + c;
  if (!(curvature > 0.0)) return 0.0;
  return std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
}

// The least of the quadratic surface fitted (least squares) to s[i][j] at x = i - 1, y = j - 1:
// the point within a step of the centre, the two coordinates traded off as the errors are
// (a slower servo with less latency fits a step almost as well). False when it does not curve
// upward both ways, or its least is beyond a step.
bool surface_vertex(const double (&s)[3][3], double& x, double& y) {
  double bx = 0, by = 0, dxx = 0, dyy = 0, exy = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double xi = i - 1, yj = j - 1;
      bx += xi * s[i][j] / 6.0, by += yj * s[i][j] / 6.0;
      exy += xi * yj * s[i][j] / 4.0;
      dxx += (xi * xi - 2.0 / 3.0) * s[i][j] / 2.0, dyy += (yj * yj - 2.0 / 3.0) * s[i][j] / 2.0;
    }
  // s ~ a + bx x + by y + dxx x^2 + exy x y + dyy y^2: the gradient is zero where
  // [2 dxx, exy; exy, 2 dyy] [x; y] = -[bx; by].
  const double det = 4.0 * dxx * dyy - exy * exy;
  if (!(dxx > 0.0) || !(det > 0.0)) return false;
  x = (-bx * 2.0 * dyy + by * exy) / det;
  y = (-by * 2.0 * dxx + bx * exy) / det;
  return std::abs(x) <= 1.0 && std::abs(y) <= 1.0;
}

struct MeanSe {
  double mean = 0.0, se = 0.0;
};
MeanSe mean_se(const std::vector<double>& x) {
  MeanSe m;
  if (x.empty()) return m;
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  if (x.size() < 2) return m;
  double ss = 0.0;
  for (double v : x) ss += (v - m.mean) * (v - m.mean);
  m.se = std::sqrt(ss / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
  return m;
}

// The grid index nearest `value` on a log scale.
std::size_t nearest(const std::vector<double>& grid, double value) {
  std::size_t best = 0;
  for (std::size_t j = 1; j < grid.size(); ++j)
    if (std::abs(std::log(grid[j] / value)) < std::abs(std::log(grid[best] / value))) best = j;
  return best;
}

std::vector<double> log_grid(double lo, double hi, int points) {
  std::vector<double> g(static_cast<std::size_t>(points));
  for (int j = 0; j < points; ++j)
    g[static_cast<std::size_t>(j)] = lo * std::pow(hi / lo, static_cast<double>(j) / (points - 1));
  return g;
}

constexpr int kFinePoints = 11;               // each fine grid's points
constexpr double kFineSpans[] = {1.3, 1.04};  // they span the last median / and * these

// The squared errors of every segment at every shift, for each value of a grid.
struct Scan {
  std::vector<double> grid;  // SI, increasing, log-spaced
  std::size_t shifts = 0;
  std::vector<std::vector<double>> table;  // [value][segment * shifts + shift]
  double at(std::size_t j, std::size_t s, std::size_t n) const { return table[j][s * shifts + n]; }
};

// The replays over `grid` on options.threads threads, each reduced at once to its errors.
Scan scan(const sim::WorldConfig& base, const ServoParameter& par, std::vector<double> grid,
          const IdentificationTrace& trace, const std::vector<Segment>& segments,
          std::size_t shifts, const FitOptions& options, int& done, int total) {
  Scan scanned;
  scanned.grid = std::move(grid);
  scanned.shifts = shifts;
  const std::size_t points = scanned.grid.size();
  scanned.table.assign(points, std::vector<double>(segments.size() * shifts));
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr failure;
  const auto work = [&] {
    for (std::size_t j; (j = next++) < points;) {
      try {
        sim::WorldConfig w = base;
        par.apply(w, scanned.grid[j]);
        const CellReplay r = replay_in_cell(w, trace);
        for (std::size_t s = 0; s < segments.size(); ++s)
          for (std::size_t n = 0; n < shifts; ++n)
            scanned.table[j][s * shifts + n] = sse(trace, r.twist, segments[s], n);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = points;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (options.progress) options.progress(done, total);
    }
  };
  std::vector<std::thread> threads;
  const int workers = std::min<int>(options.threads, static_cast<int>(points));
  for (int i = 1; i < workers; ++i) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return scanned;
}

struct Best {
  double value = 0.0, dead_time = 0.0;  // SI, s
  bool at_edge = false;                 // at the grid's first or last value
};

// Segment s at its least squared error on the scan, refined between grid values and rows: by the
// quadratic surface about it, else one way at a time.
Best best_of(const Scan& scanned, std::size_t s, std::size_t shifts, double period) {
  const std::size_t points = scanned.grid.size();
  std::size_t bj = 0, bn = 0;
  for (std::size_t j = 0; j < points; ++j)
    for (std::size_t n = 0; n < shifts; ++n)
      if (scanned.at(j, s, n) < scanned.at(bj, s, bn)) bj = j, bn = n;
  Best b;
  b.at_edge = bj == 0 || bj + 1 == points;
  const bool inner_shift = bn > 0 && bn + 1 < shifts;
  double dj = 0.0, dn = 0.0;
  double around[3][3] = {};
  if (!b.at_edge && inner_shift)
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y) around[x][y] = scanned.at(bj + x - 1, s, bn + y - 1);
  if (b.at_edge || !inner_shift || !surface_vertex(around, dj, dn)) {
    const auto at = [&](std::size_t j, std::size_t n) { return scanned.at(j, s, n); };
    dj = b.at_edge ? 0.0 : vertex(at(bj - 1, bn), at(bj, bn), at(bj + 1, bn));
    dn = inner_shift ? vertex(at(bj, bn - 1), at(bj, bn), at(bj, bn + 1)) : 0.0;
  }
  b.value = scanned.grid[bj] * std::exp(dj * std::log(scanned.grid[1] / scanned.grid[0]));
  b.dead_time = (static_cast<double>(bn) + dn) * period;
  return b;
}

}  // namespace

void ServoParameter::apply(sim::WorldConfig& world, double value) const {
  if (field == "arm.joint_bandwidth") {
    world.arm.joint_bandwidth = value;
  } else {
    world.servo.weld_timeconst = value;
  }
}

ServoParameter servo_parameter(const sim::WorldConfig& world, int points) {
  if (points < 3) throw std::invalid_argument("servo_parameter: a grid of at least 3 points");
  ServoParameter p;
  if (sim::has_arm(world.robot)) {
    p.field = "arm.joint_bandwidth";
    p.unit = "Hz";
    p.grid = log_grid(2.0, 100.0, points);
  } else {
    p.field = "servo.weld_timeconst";
    p.unit = "ms";
    p.unit_scale = 1e-3;
    // MuJoCo holds a constraint's time constant to two physics steps at least.
    p.grid = log_grid(std::max(0.5e-3, 2.0 * world.physics.timestep), 50e-3, points);
  }
  return p;
}

ServoFit fit_servo(const sim::WorldConfig& world, const IdentificationTrace& trace,
                   const FitOptions& options) {
  if (!(options.tail >= 0.0) || !(options.max_dead_time >= 0.0) || options.threads < 1)
    throw std::invalid_argument("fit_servo: tail and max_dead_time >= 0 s, threads >= 1");
  ServoFit fit;
  fit.parameter = servo_parameter(world, options.grid_points);
  const ServoParameter& par = fit.parameter;
  const double period = trace.period;
  const auto rows_of = [&](double s) { return static_cast<std::size_t>(std::lround(s / period)); };
  const std::vector<Segment> segments = find_segments(trace, rows_of(options.tail));
  std::array<int, 6> per_axis{};
  for (const Segment& s : segments) ++per_axis[s.axis];
  if (*std::max_element(per_axis.begin(), per_axis.end()) < 2)
    throw std::runtime_error(fmt::format(
        "{}: no axis has two states in which its written twist changes: not a trace of an "
        "identification run (skills/identify_servo.yaml)",
        trace.path));

  // Coarse to fine: the replays over the field's whole grid, then over finer grids about the
  // segments' median (the squared errors are not quadratic over a coarse step: a segment's least
  // between two coarse points is biased toward a trade of the field for latency). Each segment
  // keeps the finest scan whose grid holds its least inside.
  sim::WorldConfig base = world;
  base.servo.dead_time = 0.0;  // fitted as a shift
  const std::size_t shifts = rows_of(options.max_dead_time) + 1;
  const int total =
      static_cast<int>(par.grid.size()) + kFinePoints * static_cast<int>(std::size(kFineSpans));
  int done = 0;
  std::vector<Scan> scans;
  scans.push_back(scan(base, par, par.grid, trace, segments, shifts, options, done, total));
  std::vector<Best> best(segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s) best[s] = best_of(scans[0], s, shifts, period);
  std::vector<bool> at_edge(segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s) at_edge[s] = best[s].at_edge;
  for (const double span : kFineSpans) {
    std::vector<double> values;
    for (const Best& b : best) values.push_back(b.value);
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    const double middle = values[values.size() / 2];
    const double lo = std::max(par.grid.front(), middle / span);
    const double hi = std::min(par.grid.back(), middle * span);
    scans.push_back(scan(base, par, log_grid(lo, hi, kFinePoints), trace, segments, shifts, options,
                         done, total));
    for (std::size_t s = 0; s < segments.size(); ++s) {
      const Best finer = best_of(scans.back(), s, shifts, period);
      if (!finer.at_edge) best[s] = finer;  // else far from the others: the coarser scan's
    }
  }
  for (std::size_t s = 0; s < segments.size(); ++s) {
    SegmentFit segment;
    segment.state = trace.visits[segments[s].visit].state;
    segment.axis = segments[s].axis;
    segment.value = best[s].value;
    segment.dead_time = best[s].dead_time;
    segment.at_edge = at_edge[s];
    fit.segments.push_back(segment);
  }

  // Per axis and pooled: the mean of the segments' values and its standard error.
  std::vector<double> all_values, all_dead;
  for (int axis = 0; axis < 6; ++axis) {
    std::vector<double> axis_values, dead;
    for (const SegmentFit& f : fit.segments)
      if (f.axis == axis) axis_values.push_back(f.value), dead.push_back(f.dead_time);
    AxisFit& a = fit.axes[axis];
    a.segments = static_cast<int>(axis_values.size());
    if (a.segments < 2) continue;  // not excited: left out
    const MeanSe v = mean_se(axis_values), d = mean_se(dead);
    a.value = v.mean, a.value_se = v.se, a.dead_time = d.mean, a.dead_time_se = d.se;
    all_values.insert(all_values.end(), axis_values.begin(), axis_values.end());
    all_dead.insert(all_dead.end(), dead.begin(), dead.end());
  }
  const MeanSe v = mean_se(all_values), d = mean_se(all_dead);
  fit.value = v.mean, fit.value_se = v.se, fit.dead_time = d.mean, fit.dead_time_se = d.se;
  fit.pooled_segments = static_cast<int>(all_values.size());

  // How much of each axis's measured motion the cell reproduces, at the axis's fit and the
  // pooled one (the grid point and row nearest).
  const auto vaf = [&](int axis, double value, double dead) {
    const Scan* finest = &scans[0];  // the finest scan whose grid spans the value
    for (const Scan& sc : scans)
      if (value >= sc.grid.front() && value <= sc.grid.back()) finest = &sc;
    const Scan& scanned = *finest;
    const std::size_t j = nearest(scanned.grid, value);
    const std::size_t n = std::min(shifts - 1, rows_of(dead));
    double error = 0.0, signal = 0.0;
    for (std::size_t s = 0; s < segments.size(); ++s) {
      if (segments[s].axis != axis) continue;
      error += scanned.at(j, s, n);
      for (std::size_t k = segments[s].first; k < segments[s].end; ++k)
        signal += trace.measured[k].vector[axis] * trace.measured[k].vector[axis];
    }
    return signal > 0.0 ? 1.0 - error / signal : 0.0;
  };
  const auto shown = [&](double si) {
    return fmt::format("{:.3g} {}", si / par.unit_scale, par.unit);
  };
  for (int axis = 0; axis < 6; ++axis) {
    AxisFit& a = fit.axes[axis];
    if (a.segments < 2) {
      fit.warnings.push_back(
          fmt::format("axis {} was not excited ({} segment{}): left out of the fit",
                      kAxisNames[axis], a.segments, a.segments == 1 ? "" : "s"));
      continue;
    }
    a.vaf = vaf(axis, a.value, a.dead_time);
    a.vaf_pooled = vaf(axis, fit.value, fit.dead_time);
    const double apart = std::abs(a.value - fit.value);
    if (apart > 3.0 * std::hypot(a.value_se, fit.value_se) && apart > 0.05 * fit.value)
      fit.warnings.push_back(fmt::format(
          "axis {}: {} {} +- {}, against {} +- {} pooled: the robot's axes differ, and the cell "
          "has one {} for all six",
          kAxisNames[axis], par.field, shown(a.value), shown(a.value_se), shown(fit.value),
          shown(fit.value_se), par.field));
    if (a.vaf_pooled < 0.9)
      fit.warnings.push_back(fmt::format(
          "axis {}: the cell at the fit accounts for {:.1f} % of the measured motion (under "
          "90 %): the cell's servo does not move as this robot does",
          kAxisNames[axis], 100.0 * a.vaf_pooled));
  }
  int edges = 0;
  for (const SegmentFit& f : fit.segments) edges += f.at_edge;
  if (edges > 0)
    fit.warnings.push_back(fmt::format(
        "{} of {} segments fitted at the grid's end ({} to {}): the robot is outside what the "
        "cell's {} can be fitted over",
        edges, fit.segments.size(), shown(par.grid.front()), shown(par.grid.back()), par.field));

  sim::WorldConfig fitted = base;
  par.apply(fitted, fit.value);
  fit.replay = replay_in_cell(fitted, trace);
  fit.shift = static_cast<int>(std::min(shifts - 1, rows_of(fit.dead_time)));
  return fit;
}

}  // namespace smp::identify
