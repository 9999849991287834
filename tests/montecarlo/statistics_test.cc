#include "smp/montecarlo/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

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

TEST(Statistics, KolmogorovTailMatchesTheTabledCriticalValues) {
  // Smirnov's table of the limiting distribution: Q(1.2238) = 0.10, Q(1.3581) = 0.05,
  // Q(1.6276) = 0.01.
  EXPECT_NEAR(kolmogorov_tail(1.2238), 0.10, 1e-4);
  EXPECT_NEAR(kolmogorov_tail(1.3581), 0.05, 1e-4);
  EXPECT_NEAR(kolmogorov_tail(1.6276), 0.01, 1e-4);
  EXPECT_DOUBLE_EQ(kolmogorov_tail(0.0), 1.0);
  EXPECT_LT(kolmogorov_tail(5.0), 1e-20);
}

TEST(Statistics, KolmogorovSmirnovStatisticIsTheLargestGapOfTheTwoDistributions) {
  // F_a steps by 1/4 at 0.1 ... 0.4, F_b by 1/2 at 0.25 and 0.35: the gap is 1/2 at 0.2.
  EXPECT_DOUBLE_EQ(kolmogorov_smirnov({0.4, 0.1, 0.3, 0.2}, {0.35, 0.25}).statistic, 0.5);
  const TwoSampleTest apart = kolmogorov_smirnov({1, 2, 3, 4, 5, 6}, {7, 8, 9, 10, 11, 12});
  EXPECT_DOUBLE_EQ(apart.statistic, 1.0);
  EXPECT_LT(apart.p_value, 0.01);
  const TwoSampleTest same = kolmogorov_smirnov({1, 2, 2, 3}, {3, 2, 1, 2});  // ties together
  EXPECT_DOUBLE_EQ(same.statistic, 0.0);
  EXPECT_DOUBLE_EQ(same.p_value, 1.0);
  EXPECT_DOUBLE_EQ(kolmogorov_smirnov({NAN, 1.0}, {1.0}).statistic, 0.0);  // NaN left out
  EXPECT_DOUBLE_EQ(kolmogorov_smirnov({}, {1.0}).p_value, 1.0);
}

TEST(Statistics, KolmogorovSmirnovRejectsOneSampleIn20AtFivePercentWhenBothAreAlike) {
  // Two samples of 100 from one distribution, 2000 times: the test's size is its level.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(3.0, 0.5);
  int rejected = 0;
  for (int k = 0; k < 2000; ++k) {
    std::vector<double> a(100), b(100);
    for (double& x : a) x = normal(rng);
    for (double& x : b) x = normal(rng);
    rejected += kolmogorov_smirnov(a, b).p_value < 0.05;
  }
  EXPECT_GT(rejected, 60);   // 3 %
  EXPECT_LT(rejected, 140);  // 7 %
  // A shift of one standard deviation is found nearly always at this size.
  int found = 0;
  for (int k = 0; k < 200; ++k) {
    std::vector<double> a(100), b(100);
    for (double& x : a) x = normal(rng);
    for (double& x : b) x = normal(rng) + 0.5;
    found += kolmogorov_smirnov(a, b).p_value < 0.05;
  }
  EXPECT_GT(found, 180);
}

TEST(Statistics, McNemarExactIsTwiceTheBinomialTail) {
  EXPECT_DOUBLE_EQ(mcnemar_exact(0, 0), 1.0);
  EXPECT_NEAR(mcnemar_exact(0, 6), 2.0 / 64.0, 1e-12);           // 2 (1/2)^6
  EXPECT_NEAR(mcnemar_exact(9, 1), 2.0 * 11.0 / 1024.0, 1e-12);  // 2 (1 + 10) / 2^10
  EXPECT_DOUBLE_EQ(mcnemar_exact(5, 5), 1.0);
  EXPECT_LT(mcnemar_exact(0, 2000), 1e-300 + 1e-100);
}

}  // namespace
}  // namespace smp::montecarlo
