// Rough glass (material/rough_dielectric.h): sampling against its density from both sides,
// generalised reciprocity, energy against single-scattering GGX's known loss, the smooth
// limit, and its albedo by brute-force integration of eval() independent of sample().

#include "radiant/material/rough_dielectric.h"

#include "radiant/material/glossy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chi_square.h"
#include "radiant/math/rng.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

Vec3 inside(Vec3 w) { return {w.x, w.y, -w.z}; }

// The binned pdf is integrated by a midpoint rule of 40 x 40 cells a bin, which resolves
// lobes down to alpha 0.1 away from the poles (a refracted lobe is narrower than the
// microfacets' spread by about (eta - 1) / eta); sharper lobes are checked by their smooth limit
// and their albedo below.
TEST(RoughDielectric, SamplesFollowThePdfFromBothSides) {
  const float alphas[] = {0.1f, 0.35f, 0.8f};
  const float angles[] = {35, 65, 85};
  const int tests = int(std::size(alphas) * std::size(angles) * 2 * 2 * 2);
  const double threshold = 0.01 / tests;  // Bonferroni
  std::uint64_t seed = 100;
  for (const bool beckmann : {false, true})
  for (const float eta : {1.5f, 1.1f})
    for (const float alpha : alphas)
      for (const float theta : angles)
        for (const bool from_inside : {false, true}) {
          RoughDielectric glass{eta, alpha};
          glass.beckmann = beckmann;
          const Vec3 wo = from_inside ? inside(test::direction_at(theta, 20)) : test::direction_at(theta, 20);
          const auto r = test::chi_square_test(glass, glass, wo, 200000, seed++, 40);
          const std::string where = std::string(beckmann ? "beckmann " : "ggx ") + "eta " + std::to_string(eta) + " alpha " + std::to_string(alpha) + " at " +
                                    std::to_string(theta) + (from_inside ? " inside" : " outside");
          EXPECT_GT(r.p_value, threshold) << where << ": " << r.describe();
          EXPECT_FALSE(r.sample_where_pdf_is_zero) << where;
          EXPECT_NEAR(r.pdf_integral, r.non_delta_fraction, 0.01) << where;
        }
}

// Radiance is scaled by 1 / e^2 across the boundary, so f(a, b) n(b)^2 = f(b, a) n(a)^2, with
// n the IOR of each direction's side; reflection is plainly reciprocal.
TEST(RoughDielectric, IsReciprocalWithTheRadianceScaling) {
  const RoughDielectric glass{1.5f, 0.3f};
  std::mt19937 rng(3);
  int transmissions = 0;
  for (int i = 0; i < 2000; ++i) {
    Vec3 a = test::random_upper_direction(rng), b = test::random_upper_direction(rng);
    if (i % 2) b = inside(b);
    if (i % 4 == 3) a = inside(a);
    const float na = a.z > 0 ? 1 : 1.5f, nb = b.z > 0 ? 1 : 1.5f;
    const Rgb ab = glass.eval(a, b) * (nb * nb), ba = glass.eval(b, a) * (na * na);
    if (a.z * b.z < 0 && ab.g > 0) ++transmissions;
    ASSERT_NEAR(ab.g, ba.g, 1e-4f * std::max(1.0f, ab.g)) << i;
  }
  EXPECT_GT(transmissions, 50);
}

// The fractions of energy reflected and refracted (the refracted radiance times e^2), by
// importance sampling: together never more than 1. Single-scattering GGX loses the light that
// bounces between microfacets, which grows with roughness and towards grazing angles (and is
// largest inside, where total internal reflection bounces it more): nearly none for a nearly
// smooth boundary seen from outside.
struct Split {
  double reflected = 0, refracted = 0;
};
Split energy(const RoughDielectric& glass, Vec3 wo, int n = 400000) {
  Rng rng(9);
  Split s;
  for (int i = 0; i < n; ++i) {
    const BsdfSample b = glass.sample(wo, rng.next_float(), rng.next_vec2());
    if (!b.valid()) continue;
    if (b.wi.z * wo.z > 0) {
      s.reflected += b.value.g;
    } else {
      const float e = wo.z > 0 ? glass.eta : 1 / glass.eta;
      s.refracted += b.value.g * e * e;
    }
  }
  s.reflected /= n;
  s.refracted /= n;
  return s;
}

TEST(RoughDielectric, ConservesEnergyUpToSingleScatteringLoss) {
  for (const float alpha : {0.1f, 0.35f, 0.8f})
    for (const float theta : {0.0f, 45.0f, 75.0f})
      for (const bool from_inside : {false, true}) {
        const RoughDielectric glass{1.5f, alpha};
        const Vec3 wo = from_inside ? inside(test::direction_at(theta)) : test::direction_at(theta);
        const Split s = energy(glass, wo);
        EXPECT_LE(s.reflected + s.refracted, 1.005) << "alpha " << alpha << " at " << theta << (from_inside ? " inside" : "");
      }
  for (const float theta : {0.0f, 45.0f}) {
    const Split s = energy(RoughDielectric{1.5f, 0.1f}, test::direction_at(theta));
    EXPECT_GE(s.reflected + s.refracted, 0.985) << theta;
  }
  // More roughness loses more.
  const Vec3 wo = test::direction_at(45);
  const Split a = energy(RoughDielectric{1.5f, 0.1f}, wo), b = energy(RoughDielectric{1.5f, 0.35f}, wo),
              c = energy(RoughDielectric{1.5f, 0.8f}, wo);
  EXPECT_GT(a.reflected + a.refracted, b.reflected + b.refracted);
  EXPECT_GT(b.reflected + b.refracted, c.reflected + c.refracted);
}

// With an enormous IOR every microfacet reflects everything (F = 1): the reflection lobe is
// then a white GGX conductor, whose albedo the Glossy model (tested on its own) gives.
TEST(RoughDielectric, AtFresnelOneReflectsAsAWhiteGgxConductor) {
  for (const float alpha : {0.2f, 0.6f})
    for (const float theta : {0.0f, 50.0f}) {
      const Vec3 wo = test::direction_at(theta);
      const Split s = energy(RoughDielectric{1e6f, alpha}, wo, 200000);
      const float glossy = estimate_albedo_uncached(Glossy{Rgb(1), alpha}, wo, 65536).g;
      EXPECT_NEAR(s.reflected, glossy, 0.01) << alpha << " at " << theta;
      EXPECT_LT(s.refracted, 1e-3) << alpha << " at " << theta;
    }
}

// As alpha goes to 0 the boundary becomes the smooth one: Fresnel's R reflected, 1 - R
// refracted, total internal reflection from inside beyond the critical angle.
TEST(RoughDielectric, TheSmoothLimitIsFresnel) {
  for (const float theta : {0.0f, 30.0f, 60.0f, 80.0f})
    for (const bool from_inside : {false, true}) {
      const RoughDielectric glass{1.5f, 0.002f};
      const Vec3 wo = from_inside ? inside(test::direction_at(theta)) : test::direction_at(theta);
      const float r = fresnel_dielectric(wo.z, 1.5f);
      const Split s = energy(glass, wo, 100000);
      EXPECT_NEAR(s.reflected, r, 0.01) << theta << (from_inside ? " inside" : "");
      EXPECT_NEAR(s.refracted, 1 - r, 0.01) << theta << (from_inside ? " inside" : "");
    }
}

// The albedo that sample() gives (value / n summed) equals the integral of eval |cos| over
// the sphere computed by a fine midpoint rule, which never calls sample() or pdf().
TEST(RoughDielectric, AlbedoAgreesWithBruteForceIntegration) {
  for (const bool beckmann : {false, true})
  for (const float alpha : {0.3f, 0.7f})
    for (const bool from_inside : {false, true}) {
      RoughDielectric glass{1.33f, alpha};
      glass.beckmann = beckmann;
      const Vec3 wo = from_inside ? inside(test::direction_at(40, 10)) : test::direction_at(40, 10);
      const int nt = 1200, np = 600;
      double integral = 0;
      for (int i = 0; i < nt; ++i) {
        const double z = -1 + (i + 0.5) * 2.0 / nt;
        const double r = std::sqrt(std::max(0.0, 1 - z * z));
        for (int j = 0; j < np; ++j) {
          const double phi = (j + 0.5) * 2 * kPi / np;
          const Vec3 wi{float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)};
          integral += glass.eval(wo, wi).g * std::abs(z);
        }
      }
      integral *= (2.0 / nt) * (2 * kPi / np);
      Rng rng(5);
      double sampled = 0;
      const int n = 400000;
      for (int k = 0; k < n; ++k) sampled += glass.sample(wo, rng.next_float(), rng.next_vec2()).value.g;
      sampled /= n;
      EXPECT_NEAR(sampled, integral, 0.01 * integral) << (beckmann ? "beckmann " : "ggx ") << "alpha " << alpha
                                                       << (from_inside ? " inside" : "");
    }
}

// Anisotropic rough glass (alpha 0.1 along x, 0.4 along y, the light's azimuth between them):
// chi-square from both sides, both distributions.
TEST(RoughDielectric, AnisotropicSamplesFollowThePdf) {
  std::uint64_t seed = 900;
  for (const bool beckmann : {false, true})
    for (const float theta : {40.0f, 70.0f})
      for (const bool from_inside : {false, true}) {
        RoughDielectric glass{1.5f, 0.1f};
        glass.roughness_v = 0.4f;
        glass.beckmann = beckmann;
        ASSERT_TRUE(glass.anisotropic());
        const Vec3 wo = from_inside ? inside(test::direction_at(theta, 35)) : test::direction_at(theta, 35);
        const auto r = test::chi_square_test(glass, glass, wo, 200000, seed++, 40);
        const std::string where = std::string(beckmann ? "beckmann" : "ggx") + " at " + std::to_string(theta) +
                                  (from_inside ? " inside" : " outside");
        EXPECT_GT(r.p_value, 0.01 / 8) << where << ": " << r.describe();
        EXPECT_NEAR(r.pdf_integral, r.non_delta_fraction, 0.01) << where;
      }
}

}  // namespace
}  // namespace radiant
