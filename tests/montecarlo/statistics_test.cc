#include "smp/montecarlo/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace smp::montecarlo {
namespace {

TEST(Statistics, WilsonIntervalMatchesTheClosedForm) {
  // Wilson (1927) for 8 of 10 at z = 1.96: centre (p + z^2/2n)/(1 + z^2/n), half-width
  // z/(1 + z^2/n) sqrt(p(1-p)/n + z^2/4n^2): [0.4902, 0.9433] (Newcombe 1998, table I, method 3).
  const Interval i = wilson_interval(8, 10);
  EXPECT_NEAR(i.low, 0.4902, 5e-5);
  EXPECT_NEAR(i.high, 0.9433, 5e-5);
  // 0 of n: the lower end is 0 and the upper z^2/(n + z^2).
  const Interval none = wilson_interval(0, 500);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 3.8415 / (500 + 3.8415), 1e-6);
  // All of 500: the upper end is 1 and the lower n/(n + z^2), the bound a 99 % goal is read by.
  const Interval all = wilson_interval(500, 500);
  EXPECT_NEAR(all.high, 1.0, 1e-12);
  EXPECT_NEAR(all.low, 500.0 / (500 + 1.959963984540054 * 1.959963984540054), 1e-9);
  const Interval empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
}

TEST(Statistics, QuantileInterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({10, 20}, 0.95), 19.5);  // numpy.percentile([10, 20], 95)
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 1.0), 5.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

}  // namespace
}  // namespace smp::montecarlo
