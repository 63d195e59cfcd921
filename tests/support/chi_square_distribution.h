#pragma once
// The chi-square distribution for the goodness-of-fit tests of every sampling routine
// (materials and lights share it).

#include <cmath>

namespace radiant::test {

// Regularised upper incomplete gamma Q(a, x) = Gamma(a, x) / Gamma(a): its series for
// x < a + 1, Lentz's continued fraction otherwise (Numerical Recipes 6.2).
inline double upper_incomplete_gamma(double a, double x) {
  if (x <= 0) return 1;
  const double log_prefix = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1) {
    double term = 1 / a, sum = term;
    for (int n = 1; n < 10000 && std::abs(term) > std::abs(sum) * 1e-15; ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return 1 - sum * std::exp(log_prefix);
  }
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < 1e-15) break;
  }
  return std::exp(log_prefix) * h;
}

// P(X >= statistic) for X chi-square distributed with dof degrees of freedom.
inline double chi_square_p_value(double statistic, int dof) {
  return upper_incomplete_gamma(0.5 * dof, 0.5 * statistic);
}

}  // namespace radiant::test
