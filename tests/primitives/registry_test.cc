#include "smp/primitives/registry.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "smp/primitives/catalog.h"
#include "smp/skill/factory.h"

namespace smp {
namespace {

// The catalog is the registry's list, in its order: nothing is catalogued that is not
// registered, and every registered type is catalogued once.
template <class... T>
void expect_catalog_is(TypeList<T...>) {
  const std::array<const PrimitiveInfo*, sizeof...(T)> registered{&T::describe()...};
  const auto catalog = primitive_catalog();
  ASSERT_EQ(catalog.size(), registered.size());
  for (std::size_t i = 0; i < catalog.size(); ++i) {
    EXPECT_EQ(catalog[i], registered[i]) << "catalog entry " << i << " is " << catalog[i]->type;
    EXPECT_EQ(find_primitive(registered[i]->type), registered[i]);
  }
}

TEST(Registry, TheCatalogIsTheRegistryInOrder) {
  expect_catalog_is(AllPrimitives{});
  EXPECT_EQ(AllPrimitives::size, 17u);
  std::set<std::string_view> types;
  for (const PrimitiveInfo* info : primitive_catalog()) {
    EXPECT_TRUE(types.insert(info->type).second) << "duplicate type " << info->type;
  }
}

// The factory builds each registered type as that C++ type, the way its constructor says:
// from its Params, with the conditioned wrench, or bound to a dither and the bus.
template <class T>
void expect_factory_builds(const Signals& bus, const Wrench& wrench, Primitive* dither) {
  SCOPED_TRACE(std::string(T::describe().type));
  skill::InstanceDef def;
  def.name = "x";
  def.info = &T::describe();
  // Dither and sweep refuse a zero amplitude, their only default that cannot be built.
  const auto specs = T::param_specs();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].info.name == "linear_amplitude") def.values.emplace_back(i, Vec3(0.004, 0, 0));
  }
  Primitive* bound[] = {dither};
  const std::unique_ptr<Primitive> p = skill::build_primitive(def, bound, bus, wrench);
  ASSERT_NE(dynamic_cast<T*>(p.get()), nullptr);
  EXPECT_EQ(&p->info(), &T::describe());
}

template <class... T>
void expect_factory_builds_all(TypeList<T...>, const Signals& bus, const Wrench& wrench,
                               Primitive* dither) {
  (expect_factory_builds<T>(bus, wrench, dither), ...);
}

TEST(Registry, TheFactoryBuildsEveryRegisteredTypeAsItself) {
  const Signals bus;
  const Wrench wrench;
  Dither dither({.linear_amplitude = Vec3(0.004, 0, 0), .frequency = 1});
  expect_factory_builds_all(AllPrimitives{}, bus, wrench, &dither);
}

// A wrench-conditioning stage reads the wrench it was built with, not a copy.
TEST(Registry, AConditioningStageIsBoundToTheFactorysWrench) {
  const Signals bus;
  Wrench raw(Vec3(1, 2, 3), Vec3::Zero());
  skill::InstanceDef def;
  def.name = "lp";
  def.info = &LowPass::describe();
  const auto p = skill::build_primitive(def, {}, bus, raw);
  p->reset(bus);
  raw = Wrench(Vec3(4, 5, 6), Vec3::Zero());
  p->step(bus);
  EXPECT_EQ(p->output().wrench.force(), Vec3(4, 5, 6));
}

TEST(Registry, ABindingThatIsNotADitherIsRefusedOnItsPort) {
  const Signals bus;
  const Wrench wrench;
  Velocity not_a_dither({});
  Primitive* bound[] = {&not_a_dither};
  for (const PrimitiveInfo* info : {&Correlation::describe(), &HoleCentering::describe()}) {
    SCOPED_TRACE(std::string(info->type));
    skill::InstanceDef def;
    def.name = "x";
    def.info = info;
    try {
      skill::build_primitive(def, bound, bus, wrench);
      FAIL() << "built without a dither";
    } catch (const ParamError& e) {
      EXPECT_EQ(e.param(), info->inputs[info->type == "correlation" ? 0 : 1].name);
      EXPECT_EQ(e.detail(), "needs a dither instance");
    }
  }
}

}  // namespace
}  // namespace smp
