#include "smp/skill/sensing_chain.h"

#include <gtest/gtest.h>

#include <numbers>

#include "smp/skill/loader.h"
#include "support/alloc_counter.h"

namespace smp {
namespace {

skill::SensingDef sensing(const std::string& yaml) {
  const std::string text = "skill: s\nsensing:\n" + yaml +
                           "primitives:\n  v: {type: velocity}\nstates:\n  go: {run: [v], timeout: "
                           "{after: 1 s, to: end}}\n  end: {final: success, reason: done}\ninitial: go\n";
  skill::SkillLoad r = skill::load_skill_text(text, "sensing.yaml");
  if (!r.skill) throw std::runtime_error(r.diagnostics.text());
  return r.skill->sensing;
}

TEST(SensingChain, RemovesWeightThenBiasThenFilters) {
  skill::SensingChain chain(
      sensing("  gravity_compensation: {mass: 0.2 kg, center_of_mass: [0, 0, -0.05]}\n"
              "  tare: {window: 0.1 s}\n"
              "  low_pass: {cutoff: 20 Hz}\n"));
  Signals bus;
  // Tool tilted 30 degrees about x; the sensor reads the weight (0.2 kg at 5 cm below) + a bias.
  bus.task_T_tool.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi / 6, Vec3::UnitX()));
  const Vec3 g_tool = bus.task_T_tool.rotation().transpose() * Vec3(0, 0, -9.81);
  const Wrench weight(Vec3(0.2 * g_tool), Vec3(Vec3(0, 0, -0.05).cross(0.2 * g_tool)));
  const Wrench bias(Vec3(0.7, -0.3, 1.1), Vec3(0.02, 0.01, -0.03));
  chain.reset(bus);
  int k = 0;
  for (; !chain.ready() && k < 1000; ++k) chain.step(weight + bias, bus);
  EXPECT_EQ(k, 100);  // 0.1 s at 1 kHz
  EXPECT_LT(chain.output().vector.norm(), 1e-9);  // weight and bias gone
  // A 5 N push along tool z after the tare: through the 20 Hz filter.
  const Wrench push(Vec3(0, 0, 5), Vec3::Zero());
  test::AllocationScope scope;
  for (int i = 0; i < 50; ++i) chain.step(weight + bias + push, bus);
  EXPECT_EQ(scope.allocations(), 0u);
  const double expected = 5 * (1 - std::exp(-2 * std::numbers::pi * 20 * 50e-3));
  EXPECT_NEAR(chain.output().force().z(), expected, 1e-9);
}

TEST(SensingChain, EmptyChainPassesTheRawWrench) {
  skill::SensingChain chain(skill::SensingDef{});
  Signals bus;
  EXPECT_TRUE(chain.ready());
  const Wrench raw(Vec3(1, 2, 3), Vec3(4, 5, 6));
  EXPECT_EQ(chain.step(raw, bus).vector, raw.vector);
}

}  // namespace
}  // namespace smp
