#include "smp/config/units.h"

#include <gtest/gtest.h>

#include <numbers>

namespace smp {
namespace {

double si(std::string_view text, Quantity q) {
  const QuantityParse p = parse_quantity(text, q);
  EXPECT_TRUE(p.error.empty()) << p.error;
  return p.value;
}

TEST(Units, ConvertsWhatPeopleWriteToSi) {
  EXPECT_DOUBLE_EQ(si("5 mm/s", Quantity::kVelocity), 5e-3);
  EXPECT_DOUBLE_EQ(si("2 deg", Quantity::kAngle), 2 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(si("0.7 Hz", Quantity::kFrequency), 0.7);
  EXPECT_DOUBLE_EQ(si("4 N", Quantity::kForce), 4.0);
  EXPECT_DOUBLE_EQ(si("0.2 N m", Quantity::kTorque), 0.2);
  EXPECT_DOUBLE_EQ(si("0.2 N*m", Quantity::kTorque), 0.2);
  EXPECT_DOUBLE_EQ(si("50ms", Quantity::kTime), 0.05);
  EXPECT_DOUBLE_EQ(si("-1.5e-3", Quantity::kLength), -1.5e-3);
  EXPECT_DOUBLE_EQ(si("+16 mm", Quantity::kLength), 0.016);
  EXPECT_DOUBLE_EQ(si("2 mm/s/N", Quantity::kLinearAdmittance), 2e-3);
  EXPECT_DOUBLE_EQ(si("95 %", Quantity::kDimensionless), 0.95);
}

TEST(Units, AWrongKindOfUnitIsAnError) {
  EXPECT_EQ(parse_quantity("4 N", Quantity::kVelocity).error,
            "expected a velocity such as '5 mm/s', got a force ('4 N')");
  EXPECT_EQ(parse_quantity("5 mm/sec", Quantity::kVelocity).error,
            "unknown unit 'mm/sec'; did you mean 'mm/s'?");
  EXPECT_EQ(parse_quantity("fast", Quantity::kVelocity).error,
            "expected a velocity such as '5 mm/s', got 'fast'");
  EXPECT_EQ(parse_quantity("1e999 m", Quantity::kLength).error.empty(), false);
  EXPECT_EQ(parse_quantity("3 parsecs", Quantity::kLength).error,
            "unknown unit 'parsecs'; a length takes 'm', 'cm', 'mm' or 'um'");
}

}  // namespace
}  // namespace smp
