#pragma once
// Pearson's chi-square of sample() against a density that is itself a Monte Carlo estimate
// (the layered models' pdf() is one random walk per call, layered.h). chi_square.h treats the
// expected counts as exact, so with a noisy pdf it needs so many pdf calls per bin that their
// noise vanishes against the counts' Poisson noise (1600 a bin: minutes for the coated
// models). Here each bin's expected count comes with its own standard error, and the
// statistic divides by the sum of both variances:
//   X^2 = sum_b (O_b - E_b)^2 / (E_b + Var E_b),
// still chi-square distributed with the same degrees of freedom when the estimates are
// unbiased, so a few dozen pdf calls a bin suffice. A systematic error in the density (a
// missing Jacobian or Fresnel factor, a missing family of paths) moves E_b by a fraction of
// itself, which the variance does not hide, and the test fails.
// E_b: sub x sub strata per bin, one jittered direction in each (unbiased also where the lobe
// is sharper than a stratum, unlike a midpoint rule). Var E_b: the collapsed-strata estimate,
// neighbouring strata paired, each pair contributing (f_a - f_b)^2; conservative, since it
// counts the lobe's variation between neighbours as noise.
// Reflection only: bins cover the upper hemisphere, uniform in cos theta and phi; a sample
// below the horizon is a failure of its own.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "radiant/material/bsdf.h"
#include "radiant/math/rng.h"
#include "support/chi_square_distribution.h"

namespace radiant::test {

struct HemisphereBins {
  int theta = 12, phi = 24;  // broad lobes; 24 x 48 for sharp ones
  int sub = 6;               // strata per bin and axis; even (strata are paired)
};

struct EstimatedChiSquareResult {
  double p_value = 1;
  int dof = 0;
  double pdf_integral = 0, pdf_integral_se = 0;  // of pdf() over the hemisphere
  double non_delta_fraction = 0;                 // of the samples
  int samples = 0;
  bool sample_where_pdf_is_zero = false;
  int below_horizon = 0;
  // The standard error of pdf_integral - non_delta_fraction, both estimates.
  double integral_gap_se() const {
    const double f = non_delta_fraction;
    return std::sqrt(pdf_integral_se * pdf_integral_se + f * (1 - f) / samples);
  }
  std::string describe() const {
    return "p = " + std::to_string(p_value) + ", dof = " + std::to_string(dof) + ", integral of pdf = " +
           std::to_string(pdf_integral) + " +- " + std::to_string(pdf_integral_se) +
           ", non-delta samples = " + std::to_string(non_delta_fraction);
  }
};

template <class Sampler, class Density>
EstimatedChiSquareResult estimated_density_chi_square(const Sampler& sampler, const Density& density, Vec3 wo,
                                                      int samples, std::uint64_t seed, HemisphereBins bins = {}) {
  const int nb = bins.theta * bins.phi, sub = bins.sub;
  auto bin_of = [&](Vec3 w) {
    float phi = std::atan2(w.y, w.x);
    if (phi < 0) phi += 2 * kPi;
    const int i = std::min(bins.theta - 1, int(w.z * float(bins.theta)));
    const int j = std::min(bins.phi - 1, int(phi / (2 * kPi) * float(bins.phi)));
    return i * bins.phi + j;
  };
  EstimatedChiSquareResult r;
  r.samples = samples;
  std::vector<double> observed(nb, 0), expected(nb, 0), variance(nb, 0);
  Rng rng(seed);
  int non_delta = 0;
  for (int s = 0; s < samples; ++s) {
    const float u_lobe = rng.next_float();
    const BsdfSample bs = sampler.sample(wo, u_lobe, rng.next_vec2());
    if (!bs.valid() || bs.is_delta()) continue;
    ++non_delta;
    if (bs.wi.z <= 0) {
      ++r.below_horizon;
      continue;
    }
    observed[bin_of(bs.wi)] += 1;
  }
  r.non_delta_fraction = double(non_delta) / samples;

  Rng jitter(seed ^ 0x2545f4914f6cdd1dULL);
  const double du = 1.0 / (bins.theta * sub), dp = 2 * M_PI / (bins.phi * sub), cell = du * dp;
  std::vector<double> column(sub);  // one stratum row of a bin, along theta, for the pairing
  for (int bi = 0; bi < bins.theta; ++bi)
    for (int bj = 0; bj < bins.phi; ++bj) {
      const int b = bi * bins.phi + bj;
      for (int cj = 0; cj < sub; ++cj) {
        for (int ci = 0; ci < sub; ++ci) {
          const double z = (double(bi * sub + ci) + jitter.next_float()) * du;
          const double phi = (double(bj * sub + cj) + jitter.next_float()) * dp, rr = std::sqrt(std::max(0.0, 1 - z * z));
          const Vec3 wi{float(rr * std::cos(phi)), float(rr * std::sin(phi)), float(z)};
          column[ci] = density.pdf(wo, wi) * cell;
          expected[b] += column[ci];
        }
        for (int ci = 0; ci + 1 < sub; ci += 2) variance[b] += (column[ci] - column[ci + 1]) * (column[ci] - column[ci + 1]);
      }
      r.pdf_integral += expected[b];
      r.pdf_integral_se += variance[b];
    }
  r.pdf_integral_se = std::sqrt(r.pdf_integral_se);

  const double n = samples;
  double statistic = 0, pooled_o = 0, pooled_e = 0, pooled_v = 0;
  int kept = 0;
  for (int b = 0; b < nb; ++b) {
    const double e = expected[b] * n, v = variance[b] * n * n;
    if (e < 5) {
      pooled_o += observed[b];
      pooled_e += e;
      pooled_v += v;
      continue;
    }
    statistic += (observed[b] - e) * (observed[b] - e) / (e + v);
    ++kept;
  }
  if (pooled_e >= 5) {
    statistic += (pooled_o - pooled_e) * (pooled_o - pooled_e) / (pooled_e + pooled_v);
    ++kept;
  } else if (pooled_o > 5 * (pooled_e + 1)) {
    r.sample_where_pdf_is_zero = true;
  }
  r.dof = kept - 1;
  r.p_value = r.dof > 0 ? chi_square_p_value(statistic, r.dof) : 1;
  return r;
}

}  // namespace radiant::test
