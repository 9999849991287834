// `smp identify` against the cell itself: the identification run (skills/identify_servo.yaml) in
// a cell whose servo, latency and sensor are known, fitted with a world that does not know them,
// gives them back within stated bounds (docs/identify.md): the servo's field within 2 %, the
// latency within 0.1 ms (a tenth of the 1 ms cycle), the sensor's noise within 10 % and its bias
// within 4 of its standard errors.
#include <gtest/gtest.h>

#include <string>

#include "smp/identify/identified_sections.h"
#include "smp/identify/sensor_fit.h"
#include "smp/identify/servo_fit.h"
#include "smp/sim/cell_run.h"
#include "smp/sim/world_file.h"
#include "smp/skill/loader.h"
#include "smp/trace/trace_recorder.h"

namespace smp::identify {
namespace {

const std::string kRoot = SMP_SOURCE_DIR;

sim::WorldConfig identification_world() {
  const sim::WorldLoad w = sim::load_world_file(kRoot + "/worlds/identify_servo.yaml");
  EXPECT_TRUE(w.world) << w.diagnostics.text();
  return *w.world;
}

// The identification run in `world`, its trace with the settling rows as `smp identify` reads it.
Trace identification_run(const sim::WorldConfig& world) {
  skill::SkillLoad s = skill::load_skill_file(kRoot + "/skills/identify_servo.yaml");
  EXPECT_TRUE(s.skill) << s.diagnostics.text();
  sim::CellRun run(*s.skill, world);
  TraceRecorder::Options options;
  options.capacity = 1 << 16;  // the whole run: no drop
  options.memory_rows = TraceRows::kAll;
  TraceRecorder recorder(run.skill(), {}, options);
  const RunSummary summary =
      run.run(20.0, [&](const ControlCycle& c, const sim::Cell&) { recorder.record(c); });
  EXPECT_EQ(summary.result, "success") << summary.reason;
  EXPECT_FALSE(goal_outcome(summary).has_value());  // settings.insertion false: no goal judged
  EXPECT_LT(summary.peak_force_n, 5.0);             // N: it touched nothing
  recorder.stop();
  Trace t = recorder.take_trace();
  t.path = "identification run";
  return t;
}

// A sensor of known errors without a random walk (which a second of rows cannot tell from the
// bias) or quantization.
sim::SensorConfig known_sensor() {
  sim::SensorConfig s;
  s.bias << 0.5, -0.3, 0.2, 0.01, -0.02, 0.005;
  s.noise_std << 0.05, 0.04, 0.06, 2e-3, 1.5e-3, 1e-3;
  s.sample_rate = 500.0;
  return s;
}

void expect_sensor_recovered(const SensorFit& f, const sim::SensorConfig& truth) {
  EXPECT_NEAR(f.sample_rate, truth.sample_rate, 1e-6);
  EXPECT_GE(f.samples, 350u);
  for (int c = 0; c < 6; ++c) {
    EXPECT_NEAR(f.noise_std[c], truth.noise_std[c], 0.1 * truth.noise_std[c]) << c;
    EXPECT_NEAR(f.bias[c], truth.bias[c], 4.0 * f.bias_se[c]) << c;
    EXPECT_NEAR(f.bias_se[c], truth.noise_std[c] / std::sqrt(f.samples), 0.15 * f.bias_se[c]) << c;
  }
}

// One replay at a time: ctest runs other tests beside this one (some in real time).
FitOptions one_thread() {
  FitOptions o;
  o.threads = 1;
  return o;
}

void expect_every_axis_followed(const ServoFit& fit) {
  int pooled = 0;
  for (int axis = 0; axis < 6; ++axis) {
    EXPECT_GE(fit.axes[axis].segments, 5) << kAxisNames[axis];
    EXPECT_GT(fit.axes[axis].vaf_pooled, 0.999) << kAxisNames[axis];
    pooled += fit.axes[axis].segments;
  }
  EXPECT_EQ(fit.pooled_segments, pooled);
  EXPECT_TRUE(fit.warnings.empty()) << fit.warnings.front();
}

TEST(Identify, GivesBackTheCartesianServosTimeConstantLatencyAndSensor) {
  sim::WorldConfig robot = identification_world();  // the "robot": slower, late, another sensor
  robot.servo.weld_timeconst = 0.010;
  robot.servo.dead_time = 0.006;
  robot.sensor = known_sensor();
  const IdentificationTrace trace = identification_trace(identification_run(robot));
  EXPECT_NEAR(trace.period, 1e-3, 1e-12);

  const sim::WorldConfig cell = identification_world();  // 4 ms, no latency, the Lord sensor
  const ServoFit fit = fit_servo(cell, trace, one_thread());
  EXPECT_EQ(fit.parameter.field, "servo.weld_timeconst");
  EXPECT_NEAR(fit.value, 0.010, 0.02 * 0.010);
  EXPECT_NEAR(fit.dead_time, 0.006, 1e-4);
  expect_every_axis_followed(fit);
  std::string why;
  const std::optional<SensorFit> sensor = fit_sensor(trace, fit.replay, &why);
  ASSERT_TRUE(sensor) << why;
  expect_sensor_recovered(*sensor, robot.sensor);

  // What it writes reads back as the world's fields, to the digits written.
  const std::string text = identified_sections(fit, sensor, "test");
  const sim::WorldLoad back = sim::load_world_text("world: identified\n" + text, "identified.yaml");
  ASSERT_TRUE(back.world) << back.diagnostics.text() << text;
  EXPECT_NEAR(back.world->servo.weld_timeconst, fit.value, 1e-3 * fit.value);
  EXPECT_NEAR(back.world->servo.dead_time, fit.dead_time, 1e-3 * fit.dead_time);
  EXPECT_NEAR(back.world->sensor.sample_rate, 500.0, 1e-6);
  for (int c = 0; c < 6; ++c) {
    EXPECT_NEAR(back.world->sensor.noise_std[c], sensor->noise_std[c], 1e-3 * sensor->noise_std[c]);
    EXPECT_NEAR(back.world->sensor.bias[c], sensor->bias[c], 1e-3 * std::abs(sensor->bias[c]));
  }
}

TEST(Identify, GivesBackAFastServoWithoutLatency) {
  sim::WorldConfig robot = identification_world();
  robot.servo.weld_timeconst = 0.002;  // faster than the cell's 4 ms
  const IdentificationTrace trace = identification_trace(identification_run(robot));
  sim::WorldConfig cell = identification_world();
  cell.servo.dead_time = 0.003;  // a world's own latency is not a start: it is fitted from 0
  const ServoFit fit = fit_servo(cell, trace, one_thread());
  EXPECT_NEAR(fit.value, 0.002, 0.02 * 0.002);
  EXPECT_LT(fit.dead_time, 1e-4);
  expect_every_axis_followed(fit);
}

TEST(Identify, GivesBackAnArmsJointBandwidthAndLatency) {
  sim::WorldConfig robot = identification_world();
  robot.robot = sim::RobotKind::kPuma560;  // its default base, as worlds/*_puma560.yaml
  robot.arm.joint_bandwidth = 15.0;        // Hz, against the cell's 25
  robot.servo.dead_time = 0.004;
  const IdentificationTrace trace = identification_trace(identification_run(robot));
  sim::WorldConfig cell = identification_world();
  cell.robot = sim::RobotKind::kPuma560;
  const ServoFit fit = fit_servo(cell, trace, one_thread());
  EXPECT_EQ(fit.parameter.field, "arm.joint_bandwidth");
  EXPECT_NEAR(fit.value, 15.0, 0.02 * 15.0);
  EXPECT_NEAR(fit.dead_time, 0.004, 1e-4);
  expect_every_axis_followed(fit);
  const std::vector<std::string> sets = identified_overrides(fit);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].rfind("arm.joint_bandwidth=", 0), 0u) << sets[0];
}

TEST(Identify, SaysWhatATraceLacks) {
  Trace t = parse_trace(
      "seq,t,state,phase,events,supervisor,out_vx\n0,0,still,running,,ok,0\n1,0.001,still,running,,"
      "ok,0\n",
      "short.csv", TraceRows::kAll);
  try {
    identification_trace(t);
    FAIL() << "a trace without out_vy was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("short.csv: no column 'out_vy'"), std::string::npos)
        << e.what();
  }
}

TEST(Identify, RefusesATraceThatExcitesNoAxisAndReadsNoSensorWithoutItsStillState) {
  // A trace of a skill that holds still: no segment to fit, and a sensor read from its still rows
  // only when they are named so.
  sim::WorldConfig world = identification_world();
  skill::SkillLoad s = skill::load_skill_text(
      "skill: hold\nsettings: {insertion: false}\nprimitives: {still: {type: velocity}}\n"
      "states:\n  resting: {run: [still], timeout: {after: 0.5 s, to: done}}\n"
      "  done: {final: success, reason: held}\ninitial: resting\n",
      "hold.yaml");
  ASSERT_TRUE(s.skill) << s.diagnostics.text();
  sim::CellRun run(*s.skill, world);
  TraceRecorder::Options options;
  options.memory_rows = TraceRows::kAll;
  TraceRecorder recorder(run.skill(), {}, options);
  run.run(5.0, [&](const ControlCycle& c, const sim::Cell&) { recorder.record(c); });
  recorder.stop();
  Trace t = recorder.take_trace();
  t.path = "hold.csv";
  const IdentificationTrace trace = identification_trace(t);
  EXPECT_THROW(fit_servo(world, trace), std::runtime_error);
  std::string why;
  EXPECT_FALSE(fit_sensor(trace, replay_in_cell(world, trace), &why));
  EXPECT_EQ(why, "the trace has no state 'still' (the tool at rest)");
  EXPECT_TRUE(fit_sensor(trace, replay_in_cell(world, trace), &why, "resting"));
}

}  // namespace
}  // namespace smp::identify
