#include "smp/montecarlo/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace smp::montecarlo {

Interval wilson_interval(std::size_t successes, std::size_t n, double z) {
  if (n == 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  // The ends are exactly 0 and 1 at 0 and n successes (rounding would leave 1e-19 there).
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half),
          successes == n ? 1.0 : std::min(1.0, centre + half)};
}

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = p * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

double kolmogorov_tail(double lambda) {
  if (lambda < 1e-3) return 1.0;  // (the series converges slowly there; Q is 1 to 1e-300)
  double sum = 0.0, sign = 1.0;
  for (int j = 1; j <= 100; ++j) {
    const double term = sign * std::exp(-2.0 * j * j * lambda * lambda);
    sum += term;
    if (std::abs(term) < 1e-16 * std::abs(sum)) break;
    sign = -sign;
  }
  return std::clamp(2.0 * sum, 0.0, 1.0);
}

TwoSampleTest kolmogorov_smirnov(std::vector<double> a, std::vector<double> b) {
  const auto nan = [](double x) { return std::isnan(x); };
  a.erase(std::remove_if(a.begin(), a.end(), nan), a.end());
  b.erase(std::remove_if(b.begin(), b.end(), nan), b.end());
  if (a.empty() || b.empty()) return {};
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double n = static_cast<double>(a.size()), m = static_cast<double>(b.size());
  double d = 0.0;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);  // both functions step at x (ties together)
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
    d = std::max(d, std::abs(static_cast<double>(i) / n - static_cast<double>(j) / m));
  }
  const double en = std::sqrt(n * m / (n + m));
  return {d, kolmogorov_tail((en + 0.12 + 0.11 / en) * d)};
}

double mcnemar_exact(std::size_t b, std::size_t c) {
  const std::size_t n = b + c, k = std::min(b, c);
  if (n == 0) return 1.0;
  // P(X <= k) = sum_i C(n, i) / 2^n, in logs (n may be thousands).
  double p = 0.0;
  const double nn = static_cast<double>(n);
  for (std::size_t i = 0; i <= k; ++i) {
    const double ii = static_cast<double>(i);
    const double log_term = std::lgamma(nn + 1.0) - std::lgamma(ii + 1.0) -
                            std::lgamma(nn - ii + 1.0) - nn * std::log(2.0);
    p += std::exp(log_term);
  }
  return std::min(1.0, 2.0 * p);
}

}  // namespace smp::montecarlo
