#pragma once
// Shared helpers of the light tests: Monte Carlo irradiance estimates from sample_li, and a
// chi-square goodness-of-fit test of sampled directions against a claimed density.

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "radiant/light/delta_lights.h"
#include "radiant/light/light.h"
#include "radiant/math/frame.h"
#include "radiant/math/rng.h"
#include "support/chi_square_distribution.h"

namespace radiant::test {

// E = integral of L cos over the hemisphere of `normal`, estimated from n samples of
// sample_li (red channel): the estimator f * value * cos / pdf with f = 1.
template <class L>
double estimate_irradiance(const L& light, Vec3 receiver, Vec3 normal, int n, std::uint64_t seed = 7);

// Root-mean-square error of estimate_irradiance over `runs` seeds: it falls as 1/sqrt(n)
// reliably, where the error of one run can rise by chance.
template <class L>
double rms_error(const L& light, Vec3 receiver, Vec3 normal, int n, double exact, int runs = 8) {
  double sum = 0;
  for (int r = 0; r < runs; ++r) {
    const double e = estimate_irradiance(light, receiver, normal, n, std::uint64_t(100 + r)) - exact;
    sum += e * e;
  }
  return std::sqrt(sum / runs);
}

template <class L>
double estimate_irradiance(const L& light, Vec3 receiver, Vec3 normal, int n, std::uint64_t seed) {
  Rng rng(seed, 1);
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const LightSample s = light.sample_li(receiver, normal, rng.next_vec2());
    if (!s.valid()) continue;
    const float c = dot(s.wi, normal);
    if (c > 0) sum += double(s.value.r) * c / s.pdf;
  }
  return sum / n;
}

// Exact irradiance from a set of delta sources.
inline double irradiance_from(const DeltaLights& lights, Vec3 receiver, Vec3 normal) {
  double e = 0;
  auto add = [&](const LightSample& s) {
    if (s.valid()) e += double(s.value.r) * std::max(0.0f, dot(s.wi, normal)) / s.pdf;
  };
  lights.for_each_sample(receiver, normal, add);
  return e;
}

// p-value of Pearson's chi-square statistic: bins with an expected count under 5 are pooled
// (smallest first) until the pool reaches 5. A bin that is expected empty yet observed is an
// immediate failure (p = 0).
inline double chi_square_p_value(const std::vector<double>& observed, const std::vector<double>& expected) {
  std::vector<std::size_t> order(observed.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return expected[a] < expected[b]; });
  double chi2 = 0, pooled_obs = 0, pooled_exp = 0;
  int dof = 0;
  for (std::size_t i : order) {
    if (expected[i] == 0) {
      if (observed[i] > 0) return 0;
      continue;
    }
    if (expected[i] < 5 || pooled_exp > 0) {
      pooled_obs += observed[i];
      pooled_exp += expected[i];
      if (pooled_exp < 5) continue;
      chi2 += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
      pooled_obs = pooled_exp = 0;
      ++dof;
      continue;
    }
    chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
    ++dof;
  }
  if (pooled_exp > 0) {  // a remainder below 5: fold it into the statistic anyway
    chi2 += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
    ++dof;
  }
  return chi_square_p_value(chi2, dof - 1);
}

// Bins directions in (cos theta, phi) about `axis` for theta in [0, theta_max], which must
// enclose every direction the sampler can produce (one sampled outside fails the test). Expected counts integrate `pdf` (solid angle) over each bin by
// a sub-grid midpoint rule, so the claimed density is tested, not its sampling formula.
struct DirectionChiSquare {
  Vec3 axis{0, 0, 1};
  float theta_max = kPi;
  int theta_bins = 10, phi_bins = 20;
  // Quadrature points per bin; many in theta, since a light's edge may cut a ring thinly.
  int sub_theta = 128, sub_phi = 16;

  double p_value(const std::function<std::optional<Vec3>(Vec2)>& sample,
                 const std::function<double(Vec3)>& pdf, int n, std::uint64_t seed = 3) const {
    const Frame frame = Frame::from_normal(axis);
    const double cos_max = theta_max >= kPi ? -1.0 : std::cos(double(theta_max));  // float pi is not quite pi
    const std::size_t bins = std::size_t(theta_bins * phi_bins);
    std::vector<double> observed(bins + 1, 0), expected(bins + 1, 0);
    Rng rng(seed, 2);
    for (int i = 0; i < n; ++i) {
      const auto w = sample(rng.next_vec2());
      if (!w) continue;  // an invalid sample carries no direction; the pdf must not count it
      const Vec3 l = frame.to_local(*w);
      const double c = std::clamp(double(l.z), -1.0, 1.0);
      if (c < cos_max) { observed[bins] += 1; continue; }
      const int ti = std::min(theta_bins - 1, int((1 - c) / (1 - cos_max) * theta_bins));
      double phi = std::atan2(double(l.y), double(l.x));
      if (phi < 0) phi += 2 * M_PI;
      const int pi = std::min(phi_bins - 1, int(phi / (2 * M_PI) * phi_bins));
      observed[std::size_t(ti * phi_bins + pi)] += 1;
    }
    for (int ti = 0; ti < theta_bins; ++ti)
      for (int pi = 0; pi < phi_bins; ++pi) {
        double integral = 0;
        const double dc = (1 - cos_max) / (theta_bins * sub_theta), dphi = 2 * M_PI / (phi_bins * sub_phi);
        for (int a = 0; a < sub_theta; ++a)
          for (int b = 0; b < sub_phi; ++b) {
            const double c = 1 - (ti * sub_theta + a + 0.5) * dc;
            const double phi = (pi * sub_phi + b + 0.5) * dphi;
            const double s = std::sqrt(std::max(0.0, 1 - c * c));
            const Vec3 w = frame.to_world({float(s * std::cos(phi)), float(s * std::sin(phi)), float(c)});
            integral += pdf(normalize(w)) * dc * dphi;
          }
        expected[std::size_t(ti * phi_bins + pi)] = integral * n;
      }
    expected[bins] = 0;  // observed there means a direction outside the claimed support
    return chi_square_p_value(observed, expected);
  }
};

}  // namespace radiant::test
