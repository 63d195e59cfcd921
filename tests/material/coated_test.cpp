// Coated diffuse and coated conductor (material/layered.h): sampling against the density
// estimate, sample weights against eval, determinism. Energy, limits and closed forms are in
// coated_energy_test.cpp.
//
// eval() and pdf() are stochastic estimates (a random walk per call, seeded by the
// directions), so the usual tests are adapted, and every tolerance comes from the estimated
// standard error of what is compared (a few walks suffice where their noise is accounted for):
//  - chi-square: pdf() is an unbiased estimate of the density with which sample() draws wi
//    (layered.h explains how); estimated_density_chi_square.h bins the samples against it,
//    each bin's expected count with its own variance. A systematic error (a missing Fresnel
//    or Jacobian factor, a missing family of paths) shifts every stratum alike and fails it:
//    the mutant test below shows that for a Jacobian dropped from the smooth coat's exit.
//    Four configurations cover the density's code paths: a sharp rough coat, a medium over a
//    mirror (the delta chains), a rough metal under a smooth coat, a rough coat over a medium.
//  - value == eval |cos| / pdf holds for a walk only in expectation, so it is checked in
//    expectation: per bin, the mean of sample().value over the samples that land in the bin
//    against the integral of eval() |cos| over it. The pdf a sample reports must be exactly
//    pdf(wo, wi), the deterministic function MIS needs.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "coated_cases.h"
#include "estimated_density_chi_square.h"
#include "radiant/math/rng.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

using test::coated_cases;
using test::coated_diffuse;
using test::coated_metal;
using test::CoatedView;

struct ChiSquareCase {
  std::string name;
  test::Coated model;
  float theta;
  test::HemisphereBins bins;
};

TEST(Coated, SamplesFollowThePdfEstimate) {
  // A metal base leaves a narrow lobe whose density each walk finds only by chance: 4 walks a
  // call (nsamples 4) and more strata, which changes the estimate's noise, not its mean.
  CoatedConductor rough_metal = coated_metal(0, 0.3f);
  rough_metal.samples = 4;
  const ChiSquareCase cases[] = {
      {"diffuse, coat 0.05", coated_diffuse(0.05f), 70, {12, 24, 8}},
      {"smooth metal, smooth coat, medium", coated_metal(0, 0, 0.4f, Rgb(0.9f), 0.3f), 20, {12, 24, 8}},
      {"metal 0.3, smooth coat", rough_metal, 45, {12, 24, 12}},
      {"diffuse, coat 0.2, medium", coated_diffuse(0.2f, Rgb(0.7f), 0.3f, {0.9f, 0.6f, 0.3f}, -0.3f), 70, {12, 24, 6}},
  };
  // The walks' heavy tails make the statistic a little heavier-tailed than chi-square (over
  // 20 seeds the smallest p was 0.001 to 0.08 per case), hence 1e-3 a case, not 0.01 / 4.
  std::uint64_t seed = 40;
  for (const auto& c : cases) {
    const auto r = test::estimated_density_chi_square(CoatedView{c.model}, CoatedView{c.model},
                                                      test::direction_at(c.theta, 30), 30000, seed++, c.bins);
    EXPECT_GT(r.p_value, 1e-3) << c.name << ": " << r.describe();
    EXPECT_FALSE(r.sample_where_pdf_is_zero) << c.name;
    EXPECT_EQ(r.below_horizon, 0) << c.name;
    EXPECT_NEAR(r.pdf_integral, r.non_delta_fraction, 4.5 * r.integral_gap_se()) << c.name << ": " << r.describe();
  }
}

// The density estimate with the smooth coat's refraction Jacobian left out (a plausible
// slip: the inside lobe's density taken for the outside's). The same test must reject it.
struct WithoutExitJacobian {
  CoatedDiffuse model;
  float pdf(Vec3 wo, Vec3 wi) const {
    const Layered<Lambert> l = model.layers();
    const auto exit = l.smooth_exit(wi);
    if (!exit.valid) return l.pdf(wo, wi);
    const float jacobian = wi.z / (l.top.eta * l.top.eta * exit.v.z);
    return l.pdf(wo, wi) / jacobian;
  }
};
TEST(Coated, ChiSquareRejectsADensityWithoutTheRefractionJacobian) {
  const CoatedDiffuse model = coated_diffuse(0);
  const auto r = test::estimated_density_chi_square(model, WithoutExitJacobian{model}, test::direction_at(40), 30000, 7);
  EXPECT_LT(r.p_value, 1e-6) << r.describe();
}

// A Monte Carlo estimate and its variance, from independent terms.
struct Tally {
  double sum = 0, sum2 = 0;
  void add(double x) { sum += x, sum2 += x * x; }
};

// Per bin of a coarse grid on the hemisphere: the samples' mean value (the value of every
// sample over n, zero outside the bin: its variance from the sum of squares) against the
// integral of eval |cos| (eval only: no sample(), no pdf()), sub x sub jittered strata a bin
// with the collapsed-strata variance of estimated_density_chi_square.h. Each bin and the
// non-delta total must agree within 5 standard errors of the difference: a factor of pi or
// eta^2 in eval fails every bin; a Fresnel factor (5% or more) fails the total, whose
// standard error is kept below 1%.
TEST(Coated, SampleValuesAgreeWithEvalInExpectation) {
  constexpr int nt = 4, np = 4, sub = 32, n = 100000;
  // A metal base leaves eval one way out, the coat's lobe met at a random point: far noisier
  // walks, so 4 of them a call (a mean unchanged); under a smooth coat with a medium, 2.
  CoatedConductor metal = coated_metal(0.4f, 0.2f, 0.2f, Rgb(0.5f), 0.8f), mirror = coated_metal(0, 0, 0.4f, Rgb(0.9f), 0.3f);
  metal.samples = 4;
  mirror.samples = 2;
  const ChiSquareCase cases[] = {
      {"diffuse, smooth coat", coated_diffuse(0), 20, {}},
      {"diffuse, coat 0.3", coated_diffuse(0.3f, {0.9f, 0.4f, 0.1f}), 65, {}},
      {"smooth metal, smooth coat, medium", mirror, 65, {}},
      {"metal 0.2, coat 0.4, medium", metal, 20, {}},
  };
  for (const auto& c : cases) {
    const Vec3 wo = test::direction_at(c.theta, 30);
    std::vector<Tally> sampled(nt * np), integrated(nt * np);
    Rng rng(3);
    for (int i = 0; i < n; ++i) {
      const BsdfSample s = test::sample(c.model, wo, rng.next_float(), rng.next_vec2());
      if (!s.valid() || s.is_delta()) continue;
      ASSERT_GT(s.wi.z, 0) << c.name;
      const int it = std::min(nt - 1, int(s.wi.z * nt));
      float phi = std::atan2(s.wi.y, s.wi.x);
      if (phi < 0) phi += 2 * kPi;
      const int ip = std::min(np - 1, int(phi / (2 * kPi) * np));
      sampled[it * np + ip].add(s.value.g);
    }
    Rng jitter(17);
    const double dz = 1.0 / (nt * sub), dp = 2 * M_PI / (np * sub);
    for (int i = 0; i < nt * sub; ++i)
      for (int j = 0; j < np * sub; j += 2) {
        double pair[2];
        for (int k = 0; k < 2; ++k) {
          const double z = (double(i) + jitter.next_float()) * dz, r = std::sqrt(1 - z * z);
          const double phi = (double(j + k) + jitter.next_float()) * dp;
          const Vec3 wi{float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)};
          pair[k] = test::eval(c.model, wo, wi).g * z * dz * dp;
        }
        Tally& t = integrated[(i / sub) * np + j / sub];
        t.sum += pair[0] + pair[1];
        t.sum2 += (pair[0] - pair[1]) * (pair[0] - pair[1]);  // collapsed strata: the variance itself
      }
    double total_s = 0, total_i = 0, var_s = 0, var_i = 0;
    for (int b = 0; b < nt * np; ++b) {
      const double ms = sampled[b].sum / n, vs = (sampled[b].sum2 / n - ms * ms) / n;
      const double mi = integrated[b].sum, vi = integrated[b].sum2;
      total_s += ms, total_i += mi, var_s += vs, var_i += vi;
      EXPECT_NEAR(ms, mi, 5 * std::sqrt(vs + vi) + 1e-5) << c.name << ", bin " << b;
    }
    // The delta part (coat mirror, mirror chains) has no eval and is left out of both sides.
    EXPECT_NEAR(total_s, total_i, 5 * std::sqrt(var_s + var_i)) << c.name;
    EXPECT_LT(std::sqrt(var_s + var_i), 0.01 * total_i) << c.name << ": too noisy to catch a Fresnel factor";
  }
}

TEST(Coated, SamplesReportTheirExactPdfAndDeclaredFlags) {
  std::mt19937 dirs(11);
  for (const auto& c : coated_cases()) {
    Rng rng(5);
    int produced = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 wo = test::random_upper_direction(dirs);
      const BsdfSample s = test::sample(c.model, wo, rng.next_float(), rng.next_vec2());
      if (!s.valid()) continue;
      ASSERT_TRUE(s.value.is_finite()) << c.name;
      ASSERT_NEAR(length(s.wi), 1, 1e-4f) << c.name;
      if (s.is_delta()) continue;
      ASSERT_EQ(s.flags & test::flags(c.model), s.flags) << c.name << ": a flag the model does not declare";
      ++produced;
      ASSERT_EQ(s.pdf, test::pdf(c.model, wo, s.wi)) << c.name;
      ASSERT_GT(s.pdf, 0) << c.name;
    }
    EXPECT_GT(produced, 500) << c.name;
  }
}

// The integrator asks eval and pdf about the same pair more than once (light sampling, then
// MIS): each must answer the same every time, and sample() must be a function of its numbers.
TEST(Coated, EvalPdfAndSampleAreDeterministic) {
  std::mt19937 dirs(2);
  for (const auto& c : coated_cases())
    for (int i = 0; i < 200; ++i) {
      const Vec3 wo = test::random_upper_direction(dirs), wi = test::random_upper_direction(dirs);
      ASSERT_EQ(test::eval(c.model, wo, wi), test::eval(c.model, wo, wi)) << c.name;
      ASSERT_EQ(test::pdf(c.model, wo, wi), test::pdf(c.model, wo, wi)) << c.name;
      const BsdfSample a = test::sample(c.model, wo, 0.3f, {0.6f, 0.2f}), b = test::sample(c.model, wo, 0.3f, {0.6f, 0.2f});
      ASSERT_EQ(a.wi, b.wi) << c.name;
      ASSERT_EQ(a.value, b.value) << c.name;
      ASSERT_EQ(test::eval(c.model, wo, -wi), Rgb(0)) << c.name << ": reflection only";
      ASSERT_EQ(test::pdf(c.model, wo, -wi), 0) << c.name;
    }
}

}  // namespace
}  // namespace radiant
