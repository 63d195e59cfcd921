// sample() draws directions with exactly the density pdf() reports: Pearson's chi-square test
// (chi_square.h) for every non-delta model at several angles of incidence, at significance
// 0.01 shared among all of them (Bonferroni), as in pbrt's and Mitsuba's test suites.

#include <gtest/gtest.h>

#include "chi_square.h"
#include "model_cases.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

constexpr float kIncidence[] = {0, 35, 65, 85};

TEST(ChiSquare, IncompleteGammaMatchesKnownChiSquareQuantiles) {
  // Tabulated upper quantiles: P(X >= x) for the chi-square distribution.
  EXPECT_NEAR(test::chi_square_p_value(6.634897, 1), 0.01, 1e-6);
  EXPECT_NEAR(test::chi_square_p_value(3.841459, 1), 0.05, 1e-6);
  EXPECT_NEAR(test::chi_square_p_value(23.209251, 10), 0.01, 1e-6);
  EXPECT_NEAR(test::chi_square_p_value(124.342113, 100), 0.05, 1e-6);   // continued fraction
  EXPECT_NEAR(test::chi_square_p_value(2, 2), std::exp(-1.0), 1e-12);   // closed form for dof 2
}

TEST(ChiSquare, HasThePowerToCatchASlightlyWrongDensity) {
  // Samples of a Phong lobe of exponent 12 binned against the pdf of exponent 10 (and a
  // GGX lobe of alpha 0.33 against 0.3) must be rejected; the right pairs must pass.
  const Phong sharper{Rgb(0), Rgb(1), 12}, phong{Rgb(0), Rgb(1), 10};
  const Glossy narrower{Rgb(1), 0.3f}, glossy{Rgb(1), 0.33f};
  const Vec3 wo = test::direction_at(30);
  EXPECT_LT(test::chi_square_test(sharper, phong, wo, 100000, 1).p_value, 1e-6);
  EXPECT_LT(test::chi_square_test(narrower, glossy, wo, 100000, 2).p_value, 1e-6);
  EXPECT_GT(test::chi_square_test(phong, phong, wo, 100000, 3).p_value, 1e-4);
  EXPECT_GT(test::chi_square_test(glossy, glossy, wo, 100000, 4).p_value, 1e-4);
}

TEST(ChiSquare, SamplesFollowThePdfForEveryModel) {
  const auto cases = test::non_delta_cases();
  const int tests = static_cast<int>(cases.size() * std::size(kIncidence));
  const double threshold = 0.01 / tests;  // Bonferroni
  std::uint64_t seed = 1;
  for (const auto& c : cases) {
    for (float theta : kIncidence) {
      const Vec3 wo = test::direction_at(theta, 20);
      const auto r = test::chi_square_test(c.bsdf, wo, 100000, seed++, c.chi_square_sub);
      EXPECT_GT(r.p_value, threshold) << c.name << " at " << theta << " degrees: " << r.describe();
      EXPECT_FALSE(r.sample_where_pdf_is_zero) << c.name << " at " << theta << " degrees";
      // The pdf integrates to the probability of a non-delta sample (1 where all lobes are
      // smooth); a lobe that dips below the horizon loses those samples on both sides.
      EXPECT_NEAR(r.pdf_integral, r.non_delta_fraction, 0.01) << c.name << " at " << theta << " degrees";
    }
  }
}

}  // namespace
}  // namespace radiant
