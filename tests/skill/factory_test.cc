#include "smp/skill/factory.h"

#include <gtest/gtest.h>

#include "smp/primitives/catalog.h"
#include "smp/primitives/dither.h"

namespace smp {
namespace {

// Every type in the catalog can be built from a definition: with its defaults it is built, or
// refused by its own parameter checks (a required parameter's default), never "no builder".
TEST(Factory, EveryCatalogTypeHasABuilder) {
  const Signals bus;
  const Wrench wrench;
  Dither dither({.linear_amplitude = Vec3(0.004, 0, 0), .frequency = 1});
  Primitive* bound[] = {&dither};
  for (const PrimitiveInfo* info : primitive_catalog()) {
    SCOPED_TRACE(std::string(info->type));
    skill::InstanceDef def;
    def.name = "x";
    def.info = info;
    try {
      auto p = skill::build_primitive(def, bound, bus, wrench);
      ASSERT_NE(p, nullptr);
      EXPECT_EQ(&p->info(), info);
    } catch (const ParamError& e) {
      EXPECT_NE(e.param(), "type") << e.what();
    }
  }
}

}  // namespace
}  // namespace smp
