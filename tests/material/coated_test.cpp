// Coated diffuse and coated conductor (material/layered.h): sampling against the density
// estimate, sample weights against eval, determinism. Energy, limits and closed forms are in
// coated_energy_test.cpp.
//
// eval() and pdf() are stochastic estimates (a random walk per call, seeded by the
// directions), so the usual tests are adapted:
//  - chi-square: pdf() is an unbiased estimate of the density with which sample() draws wi
//    (layered.h explains how). The expected count of a bin is the midpoint rule over 40 x 40
//    cells, each cell its own direction and so its own independent walk: the bin averages
//    1600 estimates, whose noise is then small against the counts' Poisson noise. What it
//    cannot average away is a systematic error (a missing Fresnel or Jacobian factor, a
//    missing family of paths): that shifts every cell alike, and the test fails. The
//    mutant test below shows it does, for a Jacobian dropped from the smooth coat's exit.
//  - value == eval |cos| / pdf holds for a walk only in expectation, so it is checked in
//    expectation: per bin, the mean of sample().value over the samples that land in the bin
//    against the integral of eval() |cos| over it (again many independent walks). The pdf
//    a sample reports must be exactly pdf(wo, wi), the deterministic function MIS needs.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "chi_square.h"
#include "coated_cases.h"
#include "radiant/math/rng.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

using test::coated_cases;
using test::CoatedView;

TEST(Coated, SamplesFollowThePdfEstimate) {
  const auto all = coated_cases();
  const float angles[] = {20, 70};
  const double threshold = 0.01 / double(all.size() * std::size(angles));  // Bonferroni
  std::uint64_t seed = 40;
  for (const auto& c : all)
    for (const float theta : angles) {
      const Vec3 wo = test::direction_at(theta, 30);
      // Metal bases leave a narrow lobe whose density each walk finds only by chance: their
      // estimate averages 4 walks a call (nsamples 4), which changes its noise, not its mean.
      test::Coated model = c.model;
      if (auto* m = std::get_if<CoatedConductor>(&model)) m->samples = 4;
      const auto r = test::chi_square_test(CoatedView{model}, CoatedView{model}, wo, 60000, seed++, 40);
      const std::string where = c.name + " at " + std::to_string(theta);
      EXPECT_GT(r.p_value, threshold) << where << ": " << r.describe();
      EXPECT_FALSE(r.sample_where_pdf_is_zero) << where;
      EXPECT_NEAR(r.pdf_integral, r.non_delta_fraction, 0.01) << where;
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
  const CoatedDiffuse model = test::coated_diffuse(0);
  const auto r = test::chi_square_test(model, WithoutExitJacobian{model}, test::direction_at(40), 100000, 7, 40);
  EXPECT_LT(r.p_value, 1e-6) << r.describe();
}

// Per bin of a coarse grid on the hemisphere: the samples' mean value against the integral
// of eval |cos| (by a midpoint rule, eval only: no sample(), no pdf()). One walk of eval has
// a relative spread of about 0.75 (how many bounces it makes is random), so a bin takes 1024
// cells (2.3% noise) and the tolerance is 8%: a factor of pi or eta^2 fails it; Fresnel-sized
// errors are left to the closed forms of coated_energy_test.cpp.
TEST(Coated, SampleValuesAgreeWithEvalInExpectation) {
  constexpr int nt = 4, np = 4, sub = 32, n = 300000;
  for (const auto& base : coated_cases()) {
    // A metal base leaves eval one way out, through the coat's lobe met at a random point:
    // far noisier walks, so 16 of them a call (a mean unchanged, see the chi-square test).
    test::CoatedCase c = base;
    if (auto* m = std::get_if<CoatedConductor>(&c.model)) m->samples = 16;
    for (const float theta : {20.0f, 65.0f}) {
      const Vec3 wo = test::direction_at(theta, 30);
      std::vector<double> sampled(nt * np, 0), integrated(nt * np, 0);
      double delta_sum = 0;
      Rng rng(3);
      for (int i = 0; i < n; ++i) {
        const BsdfSample s = test::sample(c.model, wo, rng.next_float(), rng.next_vec2());
        if (!s.valid()) continue;
        if (s.is_delta()) {
          delta_sum += s.value.g;
          continue;
        }
        ASSERT_GT(s.wi.z, 0) << c.name;
        const int it = std::min(nt - 1, int(s.wi.z * nt));
        float phi = std::atan2(s.wi.y, s.wi.x);
        if (phi < 0) phi += 2 * kPi;
        const int ip = std::min(np - 1, int(phi / (2 * kPi) * np));
        sampled[it * np + ip] += s.value.g / n;
      }
      // Bins uniform in cos theta and phi; cells by the midpoint rule.
      const double dz = 1.0 / (nt * sub), dp = 2 * M_PI / (np * sub);
      for (int i = 0; i < nt * sub; ++i) {
        const double z = (i + 0.5) * dz, r = std::sqrt(1 - z * z);
        for (int j = 0; j < np * sub; ++j) {
          const double phi = (j + 0.5) * dp;
          const Vec3 wi{float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)};
          integrated[(i / sub) * np + j / sub] += test::eval(c.model, wo, wi).g * z * dz * dp;
        }
      }
      double total_sampled = delta_sum / n, total_integrated = 0;
      for (int b = 0; b < nt * np; ++b) {
        total_sampled += sampled[b];
        total_integrated += integrated[b];
        EXPECT_NEAR(sampled[b], integrated[b], 0.08 * integrated[b] + 3e-4) << c.name << " at " << theta << ", bin " << b;
      }
      // The delta part (coat mirror, mirror chains) has no eval; its sampled mean is added to
      // the total only, which then is the directional albedo both ways.
      if (delta_sum == 0) {
        EXPECT_NEAR(total_sampled, total_integrated, 0.02 * total_integrated) << c.name << " at " << theta;
      }
    }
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
