#pragma once
// The statistics a sweep reports: a binomial proportion's confidence interval and quantiles;
// and the tests `smp sweep compare` uses on two runs of the same trials.
#include <cstddef>
#include <vector>

namespace smp::montecarlo {

struct Interval {
  double low = 0.0, high = 0.0;
};

// Wilson score interval of `successes` out of `n` (Wilson 1927; Agresti & Coull 1998: good
// coverage at rates near 0 and 1, unlike the normal approximation). z = 1.96: 95 %. n = 0: [0, 1].
Interval wilson_interval(std::size_t successes, std::size_t n, double z = 1.959963984540054);

// The p-quantile (0 <= p <= 1) by linear interpolation between order statistics (Hyndman & Fan
// type 7, the default of R and numpy). NaN for no values.
double quantile(std::vector<double> values, double p);

// The two-sample Kolmogorov-Smirnov test: D, the largest distance between the two samples'
// empirical distribution functions, and its two-sided p-value by the asymptotic Kolmogorov
// distribution with Stephens' small-sample correction (Press et al., Numerical Recipes, 14.3):
// good for n m / (n + m) >= 4. NaN values are left out; an empty sample gives D = 0, p = 1.
struct TwoSampleTest {
  double statistic = 0.0;
  double p_value = 1.0;
};
TwoSampleTest kolmogorov_smirnov(std::vector<double> a, std::vector<double> b);

// Q_KS(lambda) = 2 sum_{j>=1} (-1)^(j-1) exp(-2 j^2 lambda^2): the probability that the
// Kolmogorov statistic sqrt(n) D exceeds lambda (1 at lambda = 0).
double kolmogorov_tail(double lambda);

// McNemar's exact test of paired binary outcomes: b pairs where only the first succeeded, c
// where only the second did; two-sided p = min(1, 2 P(X <= min(b, c))), X ~ Binomial(b + c, 1/2).
// 1 when b + c = 0.
double mcnemar_exact(std::size_t b, std::size_t c);

}  // namespace smp::montecarlo
