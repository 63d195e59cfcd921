// Delta lobes: the mirror direction, and smooth glass's reflection, refraction and energy.

#include <gtest/gtest.h>

#include <random>

#include "radiant/material/fresnel.h"
#include "radiant/material/material.h"
#include "radiant/math/frame.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

using test::direction_at;

TEST(Mirror, ReflectsIntoTheExactMirrorDirection) {
  const Bsdf m = Mirror{Rgb(0.9f, 0.8f, 0.7f)};
  const Vec3 s = normalize(Vec3(1, 0, 1));
  const BsdfSample r = sample(m, s, 0.3f, {0.1f, 0.9f});
  ASSERT_TRUE(r.valid());
  EXPECT_NEAR(r.wi.x, -0.70711f, 1e-5f);
  EXPECT_NEAR(r.wi.y, 0, 1e-7f);
  EXPECT_NEAR(r.wi.z, 0.70711f, 1e-5f);
  EXPECT_EQ(r.value, Rgb(0.9f, 0.8f, 0.7f));
  EXPECT_TRUE(r.is_delta());
  EXPECT_TRUE(is_delta(m));
  EXPECT_TRUE(eval(m, s, r.wi).is_black());
  EXPECT_EQ(pdf(m, s, r.wi), 0);
}

TEST(Mirror, WorldSpaceMirrorDirectionIsTwoNDotSTimesNMinusS) {
  // Through the shading frame of arbitrary normals: r = 2 (n.s) n - s.
  std::mt19937 rng(1);
  const Bsdf m = Mirror{};
  for (int i = 0; i < 500; ++i) {
    const Vec3 n = normalize(test::random_upper_direction(rng) + Vec3(0.3f, -0.2f, -0.5f));
    Vec3 s = test::random_upper_direction(rng);
    const Frame f = Frame::from_normal(n);
    if (dot(s, n) <= 0.01f) s = reflect(s, n) * -1.0f + n * (2 * dot(n, s));  // to n's side
    if (dot(s, n) <= 0.01f) continue;
    const Vec3 r = f.to_world(sample(m, f.to_local(s), 0.5f, {}).wi);
    const Vec3 expected = 2 * dot(n, s) * n - s;
    EXPECT_NEAR(length(r - expected), 0, 1e-5f);
  }
}

TEST(Dielectric, RefractsBySnellsLawAndConservesEnergy) {
  const float eta = 1.5f;
  const Bsdf glass = Dielectric{eta};
  EXPECT_TRUE(is_delta(glass));
  EXPECT_TRUE(handles_both_sides(glass));
  for (float t = 0; t < 89.5f; t += 2.5f) {
    for (bool inside : {false, true}) {
      Vec3 wo = direction_at(t, 40);
      if (inside) wo.z = -wo.z;
      const float r = fresnel_dielectric(wo.z, eta);
      const BsdfSample refl = sample(glass, wo, 0, {});
      const BsdfSample refr = sample(glass, wo, 0.99999f, {});
      ASSERT_TRUE(refl.valid());
      EXPECT_EQ(refl.flags & kBsdfReflection, kBsdfReflection);
      EXPECT_NEAR(refl.pdf, r, 1e-6f);
      EXPECT_NEAR(length(refl.wi - mirror_about_normal(wo)), 0, 1e-6f);
      if (r >= 1) {  // total internal reflection: every u_lobe reflects
        EXPECT_TRUE(inside);
        EXPECT_GT(t, 41.8f);
        EXPECT_EQ(refr.flags & kBsdfReflection, kBsdfReflection);
        continue;
      }
      ASSERT_TRUE(refr.valid()) << t;
      EXPECT_EQ(refr.flags & kBsdfTransmission, kBsdfTransmission);
      EXPECT_LT(refr.wi.z * wo.z, 0) << "refracted to the other side";
      // R + T = 1, with T from the Fresnel transmission amplitudes (not 1 - R):
      // T = (eta_t cos_t / eta_i cos_i) t^2 for each polarisation.
      const float e = inside ? 1 / eta : eta;
      const float cos_i = std::abs(wo.z), cos_t = std::abs(refr.wi.z);
      const float ts = 2 * cos_i / (cos_i + e * cos_t), tp = 2 * cos_i / (e * cos_i + cos_t);
      const float transmitted = e * cos_t / cos_i * 0.5f * (ts * ts + tp * tp);
      EXPECT_NEAR(r + transmitted, 1, 1e-5f) << t << " degrees, inside " << inside;
      EXPECT_NEAR(refl.pdf + refr.pdf, 1, 1e-6f);
      // Snell: sin_t = sin_i / e, in the plane of incidence.
      const float sin_i = std::sqrt(1 - wo.z * wo.z), sin_t = std::sqrt(1 - refr.wi.z * refr.wi.z);
      EXPECT_NEAR(sin_t, sin_i / e, 1e-5f);
      EXPECT_NEAR(refr.wi.x * wo.y - refr.wi.y * wo.x, 0, 1e-6f);
      EXPECT_LE(refr.wi.x * wo.x + refr.wi.y * wo.y, 0);
      // Radiance is compressed into the denser medium: weight 1 / eta'^2.
      EXPECT_NEAR(refr.value.g, 1 / (e * e), 1e-6f);
      EXPECT_NEAR(albedo(glass, wo).g, r + (1 - r) / (e * e), 1e-6f);
    }
  }
}

TEST(Dielectric, LobeChoiceFollowsTheFresnelReflectance) {
  // u_lobe below R reflects, above refracts: the fraction of reflected samples is R.
  const Bsdf glass = Dielectric{1.5f};
  const Vec3 wo = direction_at(60);
  int reflected = 0;
  constexpr int n = 100000;
  for (int i = 0; i < n; ++i)
    reflected += (sample(glass, wo, (float(i) + 0.5f) / float(n), {}).flags & kBsdfReflection) != 0;
  EXPECT_NEAR(double(reflected) / n, 0.089187, 1e-4);
}

TEST(SmoothConductorAndPlastic, HaveADeltaLobeAndReportIt) {
  const Bsdf gold = Conductor{};
  EXPECT_TRUE(is_delta(gold));
  const BsdfSample s = sample(gold, direction_at(45), 0.5f, {0.5f, 0.5f});
  EXPECT_NEAR(length(s.wi - mirror_about_normal(direction_at(45))), 0, 1e-6f);
  const Bsdf plastic = Plastic{Rgb(0.5f), 0, 1.5f};
  EXPECT_FALSE(is_delta(plastic));  // the body is diffuse
  EXPECT_TRUE(flags(plastic) & kBsdfSpecular);
  const BsdfSample coat = sample(plastic, direction_at(60), 0, {});
  ASSERT_TRUE(coat.is_delta());
  // Weight times the probability of the lobe is the Fresnel reflectance: white.
  EXPECT_NEAR(coat.value.r * coat.pdf, 0.089187f, 1e-5f);
  EXPECT_EQ(coat.value.r, coat.value.b);
  EXPECT_FALSE(is_delta(Bsdf(Lambert{})));
  EXPECT_FALSE(handles_both_sides(Bsdf(Lambert{})));
}

}  // namespace
}  // namespace radiant
