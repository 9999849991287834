#include "smp/config/params.h"

#include <gtest/gtest.h>

#include "smp/primitives/dither.h"
#include "smp/primitives/guarded_move.h"

namespace smp {
namespace {

TEST(Range, PrintsItsBoundsWithTheUnit) {
  EXPECT_EQ(Range::open_closed(0, 0.5).text(Quantity::kVelocity), "(0, 0.5] m/s");
  EXPECT_EQ(Range::positive().text(Quantity::kForce), "(0, inf) N");
  EXPECT_EQ(Range::closed(-2, 2).text(Quantity::kDimensionless), "[-2, 2]");
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_FALSE(Range::any().contains(NAN));
}

// The path a loader takes: values by parameter name into a Params struct, then validation.
TEST(ParamSpec, AssignsLoaderValuesByNameAndRefusesTheWrongType) {
  const auto& specs = Dither::param_specs();
  Dither::Params p;
  assign("dither", specs[2], ParamValue(0.7), p);  // frequency
  assign("dither", specs[0], ParamValue(Vec3(0.004, 0, 0)), p);
  assign("dither", specs[4], ParamValue(std::string_view("task")), p);
  EXPECT_EQ(p.frequency, 0.7);
  EXPECT_EQ(p.linear_amplitude, Vec3(0.004, 0, 0));
  EXPECT_EQ(p.frame, Frame::kTask);
  EXPECT_NO_THROW(Dither{p});
  EXPECT_THROW(assign("dither", specs[2], ParamValue(Vec3(Vec3::Zero())), p), ParamError);
  try {
    assign("dither", specs[4], ParamValue(std::string_view("world")), p);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(), "dither: parameter 'frame' expects a choice");
  }
}

TEST(ParamSpec, InheritedContactParametersAreInTheTable) {
  GuardedMove::Params p;
  for (const auto& s : GuardedMove::param_specs()) {
    if (s.info.name == "lost_distance") assign("guarded_move", s, ParamValue(0.016), p);
  }
  EXPECT_EQ(p.lost_distance, 0.016);
}

TEST(ParamSpec, NonFiniteValuesAreNamed) {
  Dither::Params p;
  p.linear_amplitude = Vec3(0.01, 0, 0);
  p.phase = INFINITY;
  try {
    Dither d(p);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(), "dither: parameter 'phase' = inf is not a finite number");
  }
}

}  // namespace
}  // namespace smp
