// The thin principled BSDF (material/principled_thin.h): Mitsuba 3's reference numbers,
// chi-square from both sides, sample values, symmetry between the sides and reciprocity,
// the diffuse-transmission and specular closed forms, the white furnace and brute-force albedo.

#include "radiant/material/principled_thin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "chi_square.h"
#include "radiant/math/rng.h"
#include "mitsuba_reference.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

Vec3 inside(Vec3 w) { return {w.x, w.y, -w.z}; }

PrincipledThin leaf() {
  PrincipledThin p;
  p.base_color = {0.3f, 0.7f, 0.2f}, p.roughness = 0.5f, p.anisotropy = 0.4f, p.spec_trans = 0.4f, p.eta = 1.33f;
  p.spec_tint = 0.3f, p.sheen = 0.5f, p.sheen_tint = 0.5f, p.flatness = 0.3f, p.diff_trans = 0.8f;
  return p;
}

// Mitsuba's src/bsdfs/tests/test_principledthin.py: pdf() and the red channel of f cos_i for a
// viewer at (1, 0, 1) (not normalised, as there) over 20 light directions.
TEST(PrincipledThin, MatchesMitsubasReferenceValues) {
  PrincipledThin p;
  p.eta = 1.5f, p.anisotropy = 0.5f, p.sheen = 0.5f, p.sheen_tint = 0.2f, p.spec_trans = 0.5f, p.flatness = 0.5f;
  p.diff_trans = 0.6f;
  const double pdf_true[] = {0.18230389058589935, 0.17071931064128876, 0.1604636013507843,  0.15113641321659088,
                             0.1424213945865631,  0.13407252728939056, 0.1259022206068039,  0.1177704930305481,
                             0.10957615822553635, 0.1012495756149292,  0.09274674206972122, 0.0840444564819336,
                             0.07513649761676788, 0.06603056192398071, 0.05674567073583603, 0.04731012135744095,
                             0.03775978833436966, 0.028136683627963066, 0.01848774217069149, 0.008863822557032108};
  const double eval_true[] = {0.04944333806633949,  0.04872140288352966,  0.047846242785453796, 0.0468028225004673,
                              0.04557877406477928,  0.04416417330503464,  0.042551249265670776, 0.04073421657085419,
                              0.03870923072099686,  0.036474503576755524, 0.03403010591864586,  0.0313769206404686,
                              0.028513599187135696, 0.025431113317608833, 0.02210502326488495,  0.01848825439810753,
                              0.014510626904666424, 0.01009628176689148,  0.005216196645051241, 3.899415020768372e-18};
  test::expect_mitsuba_reference_values(p, pdf_true, eval_true);
}

TEST(PrincipledThin, SamplesFollowThePdfFromBothSides) {
  PrincipledThin sharp;
  sharp.spec_trans = 1, sharp.roughness = 0.2f, sharp.base_color = Rgb(1);
  PrincipledThin diffuse;  // Mitsuba's defaults: diffuse reflection only
  const struct {
    const char* name;
    PrincipledThin model;
    int sub;
  } cases[] = {{"leaf", leaf(), 12}, {"sharp_sheet", sharp, 40}, {"defaults", diffuse, 12}};
  const float angles[] = {20, 50, 80};
  const double threshold = 0.01 / (std::size(cases) * std::size(angles) * 2);
  std::uint64_t seed = 40;
  for (const auto& c : cases)
    for (const float theta : angles)
      for (const bool below : {false, true}) {
        const Vec3 wo = below ? inside(test::direction_at(theta, 30)) : test::direction_at(theta, 30);
        const auto r = test::chi_square_test(c.model, c.model, wo, 300000, seed++, c.sub);
        const std::string where = std::string(c.name) + " at " + std::to_string(theta) + (below ? " below" : "");
        EXPECT_GT(r.p_value, threshold) << where << ": " << r.describe();
        EXPECT_FALSE(r.sample_where_pdf_is_zero) << where;
        EXPECT_NEAR(r.pdf_integral, r.non_delta_fraction, 0.01) << where;
      }
}

TEST(PrincipledThin, SampleValueIsEvalTimesCosOverPdf) {
  const PrincipledThin p = leaf();
  Rng rng(2);
  for (const bool below : {false, true}) {
    const Vec3 wo = below ? inside(test::direction_at(40, 10)) : test::direction_at(40, 10);
    int through = 0;
    for (int k = 0; k < 5000; ++k) {
      const BsdfSample s = p.sample(wo, rng.next_float(), rng.next_vec2());
      if (!s.valid()) continue;
      const float pd = p.pdf(wo, s.wi);
      ASSERT_NEAR(s.pdf, pd, 1e-4f * pd);
      const Rgb expected = p.eval(wo, s.wi) * (std::abs(s.wi.z) / pd);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(s.value[c], expected[c], 1e-4f * std::max(1.0f, expected[c]));
      if (s.wi.z * wo.z < 0) ++through;
    }
    EXPECT_GT(through, 1000);
  }
}

// The sheet is the same seen from either side (f(-wo, -wi) = f(wo, wi)) and its reflection is
// reciprocal. Its specular transmission is reciprocal only where both directions pass Mitsuba's
// masking test: that test asks the actual wi below the sheet (not its mirror image, which defines
// h) to see the back of h, i.e. wo.h < 2 |wi.z| h.z, which swapping wo and wi changes. Where
// the supports agree f is symmetric (the same medium on both sides: no eta scaling).
TEST(PrincipledThin, IsSymmetricAndReciprocalWhereMitsubaIs) {
  PrincipledThin p = leaf();
  p.diff_trans = 0;  // the Lambertian transmission would hide the specular one's support
  std::mt19937 rng(6);
  int both = 0, one = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vec3 wo = test::random_upper_direction(rng);
    Vec3 wi = test::random_upper_direction(rng);
    const bool through = k % 2 == 1;
    if (through) wi = inside(wi);
    const Rgb f = p.eval(wo, wi), mirrored = p.eval(-wo, -wi), back = p.eval(wi, wo);
    ASSERT_NEAR(p.pdf(-wo, -wi), p.pdf(wo, wi), 1e-5f * std::max(1.0f, p.pdf(wo, wi))) << k;
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(mirrored[c], f[c], 1e-5f * std::max(1.0f, f[c])) << k;
    if (through && (f.g > 0) != (back.g > 0)) {
      ++one;
      // wo.h < 2 |wi.z| h.z decides the support: it holds for exactly one of the two orders.
      const Vec3 h = normalize(wo + inside(wi)), hb = normalize(wi * -1.0f + inside(wo * -1.0f));
      EXPECT_NE(dot(wo, h) < 2 * -wi.z * h.z, dot(-wi, hb) < 2 * wo.z * hb.z) << k;
      continue;
    }
    if (through) ++both;
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(back[c], f[c], 2e-4f * std::max(1.0f, f[c])) << k;
  }
  EXPECT_GT(both, 500);
  std::printf("thin specular transmission: %d of 2000 random pairs lit one way only\n", one);
}

// Diffuse transmission alone (spec_trans 0): (1 - spec_trans) (diff_trans / 2) base / pi
// through the sheet, a Lambertian transmitter; diff_trans 2 reflects nothing diffusely.
TEST(PrincipledThin, DiffuseTransmissionIsLambertian) {
  PrincipledThin p;
  p.base_color = {0.6f, 0.4f, 0.2f}, p.diff_trans = 1.2f;
  std::mt19937 rng(3);
  for (int k = 0; k < 200; ++k) {
    const Vec3 wo = test::random_upper_direction(rng), wi = inside(test::random_upper_direction(rng));
    const Rgb f = p.eval(wo, wi);
    EXPECT_NEAR(f.r, 0.6 * 0.6 / M_PI, 1e-6);
    EXPECT_NEAR(f.b, 0.2 * 0.6 / M_PI, 1e-6);
  }
  PrincipledThin all_through = p;
  all_through.diff_trans = 2;
  EXPECT_TRUE(all_through.eval(test::direction_at(30), test::direction_at(50, 180)).is_black());
  const Rgb a = estimate_albedo_uncached(all_through, test::direction_at(30), 4096);
  EXPECT_NEAR(a.r, 0.6f, 1e-3f);  // a Lambertian transmitter passes its whole colour
}

// spec_trans 1, at the mirror pair h = n: reflection F(cos) D(n) G / (4 cos^2) with
// D(n) = 1 / (pi a^2), and through the sheet at the mirrored pair base (1 - F) D'(n) G' / (4 cos^2)
// with D' of roughness (0.65 eta - 0.35) roughness.
TEST(PrincipledThin, SpecularLobesHaveTheirClosedForms) {
  PrincipledThin p;
  p.spec_trans = 1, p.roughness = 0.5f, p.eta = 1.5f, p.base_color = {0.9f, 0.5f, 0.5f};
  const double deg = M_PI / 180, theta = 35 * deg, c = std::cos(theta);
  const Vec3 wo = test::direction_at(35, 0), wr = test::direction_at(35, 180), wt = inside(wr);
  const auto g1 = [&](double a) { return 2 / (1 + std::sqrt(1 + a * a * std::tan(theta) * std::tan(theta))); };
  const double f = fresnel_dielectric(float(c), 1.5f);
  const double a = 0.25, at = std::pow((0.65 * 1.5 - 0.35) * 0.5, 2);
  const double reflected = f / (M_PI * a * a) * g1(a) * g1(a) / (4 * c * c);
  const double through = 0.9 * (1 - f) / (M_PI * at * at) * g1(at) * g1(at) / (4 * c * c);
  EXPECT_NEAR(p.eval(wo, wr).g, reflected, 1e-4 * reflected);
  EXPECT_NEAR(p.eval(wo, wt).r, through, 1e-4 * through);
}

double brute_albedo(const PrincipledThin& p, Vec3 wo) {
  return test::integrate_about(Vec3(0, 0, 1), [&](Vec3 wi) { return double(p.eval(wo, wi).g) * std::abs(wi.z); }, 2048, 512);
}

// White furnace: with the base white, the specular lobes and diffuse transmission keep under 1
// (single-scattering loss only); brute force agrees with the sampler and with albedo().
TEST(PrincipledThin, WhiteFurnaceAndBruteForceAlbedo) {
  PrincipledThin white = leaf();
  white.base_color = Rgb(1), white.sheen = 0, white.flatness = 0;
  for (const float st : {1.0f, 0.5f})
    for (const float theta : {10.0f, 60.0f}) {
      white.spec_trans = st;
      white.diff_trans = 2;  // what spec_trans leaves goes through diffusely
      const Vec3 wo = test::direction_at(theta, 25);
      const double brute = brute_albedo(white, wo);
      EXPECT_LE(brute, 1.002) << st << " at " << theta;
      EXPECT_NEAR(estimate_albedo_uncached(white, wo, 100000).g, brute, 0.01 * brute) << st << " at " << theta;
    }
  const PrincipledThin p = leaf();
  for (const bool below : {false, true}) {
    const Vec3 wo = below ? inside(test::direction_at(45, 60)) : test::direction_at(45, 60);
    const double brute = brute_albedo(p, wo);
    EXPECT_NEAR(p.albedo(wo).g, brute, 0.03 * brute);
    EXPECT_NEAR(estimate_albedo_uncached(p, wo, 100000).g, brute, 0.01 * brute);
  }
}

TEST(PrincipledThin, FlagsFollowTheLobes) {
  PrincipledThin p;
  EXPECT_EQ(p.flags(), kBsdfDiffuse | kBsdfReflection);
  p.diff_trans = 0.5f;
  EXPECT_NE(p.flags() & kBsdfTransmission, 0);
  p.diff_trans = 0, p.spec_trans = 0.3f;
  EXPECT_NE(p.flags() & kBsdfTransmission, 0);
  EXPECT_NE(p.flags() & kBsdfGlossy, 0);
  EXPECT_FALSE(p.anisotropic());
  p.anisotropy = 0.5f;
  EXPECT_TRUE(p.anisotropic());
}

}  // namespace
}  // namespace radiant
