#pragma once
// Pearson's chi-square goodness-of-fit test of a BSDF's sample() against its pdf(), as pbrt
// and Mitsuba do it: bin the sphere in (cos theta, phi), count samples per bin, integrate the
// pdf over each bin for the expected counts, pool bins expected to hold fewer than 5, and
// compare the statistic with the chi-square distribution. Delta samples are not binned; the
// pdf then integrates to the non-delta probability, which is what the counts estimate.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "radiant/material/material.h"
#include "radiant/math/rng.h"
#include "support/chi_square_distribution.h"

namespace radiant::test {

struct ChiSquareResult {
  double p_value = 1;
  int dof = 0;
  double pdf_integral = 0;           // of pdf() over the sphere
  double non_delta_fraction = 0;     // of the samples
  bool sample_where_pdf_is_zero = false;
  std::string describe() const {
    return "p = " + std::to_string(p_value) + ", dof = " + std::to_string(dof) +
           ", integral of pdf = " + std::to_string(pdf_integral) +
           ", non-delta samples = " + std::to_string(non_delta_fraction);
  }
};

inline constexpr int kThetaBins = 24, kPhiBins = 48;

// Samples of `sampler` (anything with sample(wo, u_lobe, u)) against the pdf of `density`
// (anything with pdf(wo, wi)); normally both are the same model. `sub`: the midpoint rule's
// cells per bin and axis (sharper lobes need more).
template <class Sampler, class Density>
ChiSquareResult chi_square_test(const Sampler& sampler, const Density& density, Vec3 wo, int samples,
                                std::uint64_t seed, int sub = 12) {
  constexpr int bins = kThetaBins * kPhiBins;
  auto bin_of = [](Vec3 w) {
    const float u = std::clamp((w.z + 1) * 0.5f, 0.0f, 1.0f);
    float phi = std::atan2(w.y, w.x);
    if (phi < 0) phi += 2 * kPi;
    const int i = std::min(kThetaBins - 1, int(u * kThetaBins));
    const int j = std::min(kPhiBins - 1, int(phi / (2 * kPi) * kPhiBins));
    return i * kPhiBins + j;
  };
  std::vector<double> observed(bins, 0), expected(bins, 0);
  Rng rng(seed);
  int non_delta = 0;
  for (int s = 0; s < samples; ++s) {
    const float u_lobe = rng.next_float();
    const BsdfSample bs = sampler.sample(wo, u_lobe, rng.next_vec2());
    if (!bs.valid() || bs.is_delta()) continue;
    ++non_delta;
    observed[bin_of(bs.wi)] += 1;
  }
  // Expected counts: the pdf integrated over each bin by a midpoint rule in (cos theta, phi)
  // with `sub` x `sub` cells (area element d cos theta d phi is exact).
  ChiSquareResult r;
  const double du = 2.0 / kThetaBins / sub, dp = 2 * M_PI / kPhiBins / sub;
  for (int i = 0; i < kThetaBins * sub; ++i) {
    const double z = -1 + (i + 0.5) * du, rr = std::sqrt(std::max(0.0, 1 - z * z));
    for (int j = 0; j < kPhiBins * sub; ++j) {
      const double phi = (j + 0.5) * dp;
      const Vec3 wi{float(rr * std::cos(phi)), float(rr * std::sin(phi)), float(z)};
      const double p = density.pdf(wo, wi) * du * dp;
      expected[(i / sub) * kPhiBins + j / sub] += p * samples;
      r.pdf_integral += p;
    }
  }
  r.non_delta_fraction = double(non_delta) / samples;
  // Pool the small bins.
  double statistic = 0, pooled_observed = 0, pooled_expected = 0;
  int kept = 0;
  for (int b = 0; b < bins; ++b) {
    if (expected[b] < 5) {
      pooled_observed += observed[b];
      pooled_expected += expected[b];
      continue;
    }
    statistic += (observed[b] - expected[b]) * (observed[b] - expected[b]) / expected[b];
    ++kept;
  }
  if (pooled_expected >= 5) {
    statistic += (pooled_observed - pooled_expected) * (pooled_observed - pooled_expected) / pooled_expected;
    ++kept;
  } else if (pooled_observed > 5 * (pooled_expected + 1)) {
    r.sample_where_pdf_is_zero = true;
  }
  r.dof = kept - 1;
  r.p_value = r.dof > 0 ? chi_square_p_value(statistic, r.dof) : 1;
  return r;
}

// The Bsdf variant as one model.
struct BsdfModel {
  const Bsdf& bsdf;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const { return radiant::sample(bsdf, wo, u_lobe, u); }
  float pdf(Vec3 wo, Vec3 wi) const { return radiant::pdf(bsdf, wo, wi); }
};

inline ChiSquareResult chi_square_test(const Bsdf& bsdf, Vec3 wo, int samples, std::uint64_t seed, int sub = 12) {
  const BsdfModel m{bsdf};
  return chi_square_test(m, m, wo, samples, seed, sub);
}

}  // namespace radiant::test
