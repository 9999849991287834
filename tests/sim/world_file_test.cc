#include "smp/sim/world_file.h"

#include <gtest/gtest.h>

namespace smp::sim {
namespace {

TEST(WorldFile, TheProjectsWorldsLoad) {
  for (const char* name : {"dconnector_9pin", "dconnector_25pin"}) {
    const WorldLoad w = load_world_file(std::string(SMP_SOURCE_DIR) + "/worlds/" + name + ".yaml");
    ASSERT_TRUE(w.world) << w.diagnostics.text();
    EXPECT_TRUE(w.diagnostics.all().empty()) << w.diagnostics.text();
    EXPECT_EQ(w.name, name);
    EXPECT_DOUBLE_EQ(w.world->connector.clearance, 0.2e-3);
    EXPECT_DOUBLE_EQ(w.world->start.position.y(), -12e-3);
    EXPECT_GT(w.world->sensor.noise_std[0], 0.0);  // the Lord 15/50-class preset
  }
}

TEST(WorldFile, ErrorsSayWhereAndWhat) {
  const std::string text = "world: w\nconnector:\n  type: de10\n  clearence: 0.2 mm\nstart:\n  position: [0, 1 N, 0]\n";
  const WorldLoad w = load_world_text(text, "w.yaml");
  EXPECT_FALSE(w.world);
  ASSERT_EQ(w.diagnostics.error_count(), 3) << w.diagnostics.text();
  EXPECT_EQ(w.diagnostics.all()[0].text(), "w.yaml:4:3: error: connector: unknown key 'clearence'; did you mean 'clearance'?");
  EXPECT_EQ(w.diagnostics.all()[1].text(), "w.yaml:3:9: error: connector.type: expected 'de9' or 'db25'; did you mean 'de9'?");
  EXPECT_EQ(w.diagnostics.all()[2].text(),
            "w.yaml:6:17: error: start.position[1]: expected a length such as '16 mm', got a force ('1 N')");
}

TEST(WorldFile, OverridesNameFieldsByTheirDottedNameAndRulesAreChecked) {
  const std::string text = "world: w\nconnector: {clearance: 0.2 mm}\n";
  const WorldLoad ok = load_world_text(text, "w.yaml", {{"start.position_error", "[0, 1 mm, 0]"}});
  ASSERT_TRUE(ok.world) << ok.diagnostics.text();
  EXPECT_DOUBLE_EQ(ok.world->start.position_error.y(), 1e-3);
  const WorldLoad bad = load_world_text(text, "w.yaml", {{"connector.clearance", "-1 mm"}});
  ASSERT_FALSE(bad.world);
  EXPECT_EQ(bad.diagnostics.all()[0].text(),
            "--set connector.clearance=-1 mm: error: connector.clearance must be > 0 m, is -0.001");
}

TEST(WorldFile, AComponentOverrideChangesOneComponentOfAVectorAndKeepsTheOthers) {
  const std::string text = "world: w\nstart:\n  position: [0, -12 mm, -2 mm]\n";
  const WorldLoad w = load_world_text(
      text, "w.yaml", {{"start.position.z", "1 mm"}, {"start.rotation_error.x", "0.5 deg"}});
  ASSERT_TRUE(w.world) << w.diagnostics.text();
  EXPECT_DOUBLE_EQ(w.world->start.position.y(), -12e-3);
  EXPECT_DOUBLE_EQ(w.world->start.position.z(), 1e-3);
  EXPECT_DOUBLE_EQ(w.world->start.rotation_error.x(), 0.5 * 3.14159265358979323846 / 180.0);
  EXPECT_DOUBLE_EQ(w.world->start.rotation_error.y(), 0.0);

  const WorldLoad mapped = load_world_text("world: w\nstart:\n  position: {y: 3 mm}\n", "w.yaml");
  ASSERT_TRUE(mapped.world) << mapped.diagnostics.text();
  EXPECT_DOUBLE_EQ(mapped.world->start.position.y(), 3e-3);
  EXPECT_DOUBLE_EQ(mapped.world->start.position.z(), PlugStartConfig{}.position.z());  // default kept

  const WorldLoad bad_component = load_world_text(text, "w.yaml", {{"start.position.w", "1 mm"}});
  ASSERT_FALSE(bad_component.world);
  EXPECT_EQ(bad_component.diagnostics.all()[0].text(),
            "--set start.position.w=1 mm: error: 'start.position.w': a component of a 3-vector field is .x, .y or .z");
  const WorldLoad not_vector = load_world_text("world: w\nconnector: {clearance: 0.2 mm}\n", "w.yaml",
                                               {{"connector.clearance.x", "1 mm"}});
  ASSERT_FALSE(not_vector.world);
  EXPECT_EQ(not_vector.diagnostics.all()[0].text(),
            "--set connector.clearance.x=1 mm: error: 'connector.clearance.x': connector.clearance is not a 3-vector");
}

TEST(WorldFile, TheSupervisorsLimitsAreReadWithUnitsAndChecked) {
  const std::string text =
      "world: w\nsupervisor:\n  max_force: 20 N\n  max_torque: 1.5 N m\n  stale_time: 5 ms\n"
      "  max_linear_velocity: 100 mm/s\n  frozen_samples: 6\n";
  const WorldLoad ok = load_world_text(text, "w.yaml");
  ASSERT_TRUE(ok.world) << ok.diagnostics.text();
  const SupervisorLimits& l = ok.world->supervisor;
  EXPECT_DOUBLE_EQ(l.max_force, 20.0);
  EXPECT_DOUBLE_EQ(l.max_torque, 1.5);
  EXPECT_DOUBLE_EQ(l.stale_time, 5e-3);
  EXPECT_DOUBLE_EQ(l.max_linear_velocity, 0.1);
  EXPECT_EQ(l.frozen_samples, 6);
  EXPECT_DOUBLE_EQ(l.stale_fault_time, SupervisorLimits().stale_fault_time);  // a default
  // The shipped worlds turn the frozen-sensor check on for their Lord-class sensor.
  const WorldLoad de9 =
      load_world_file(std::string(SMP_SOURCE_DIR) + "/worlds/dconnector_9pin.yaml");
  ASSERT_TRUE(de9.world);
  EXPECT_EQ(de9.world->supervisor.frozen_samples, 8);

  const WorldLoad bad = load_world_text("world: w\nsupervisor:\n  max_force: -3 N\n", "w.yaml");
  ASSERT_FALSE(bad.world);
  EXPECT_EQ(bad.diagnostics.all()[0].text(),
            "w.yaml:3:3: error: supervisor.max_force must be > 0 N, is -3");
  const WorldLoad unit = load_world_text("world: w\nsupervisor: {max_torque: 2 N}\n", "w.yaml");
  ASSERT_FALSE(unit.world);
  EXPECT_EQ(unit.diagnostics.all()[0].text(),
            "w.yaml:2:26: error: supervisor.max_torque: expected a torque such as '0.2 N m', got a "
            "force ('2 N')");
  const WorldLoad key = load_world_text("world: w\nsupervisor: {max_forse: 2 N}\n", "w.yaml");
  ASSERT_FALSE(key.world);
  EXPECT_EQ(key.diagnostics.all()[0].text(),
            "w.yaml:2:14: error: supervisor: unknown key 'max_forse'; did you mean 'max_force' or "
            "'max_torque'?");
}

}  // namespace
}  // namespace smp::sim
