#pragma once
// The statistics a sweep reports: a binomial proportion's confidence interval and quantiles.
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

}  // namespace smp::montecarlo
