// The closed-form values of ../shared/PHYSICS.md, model by model.

#include <gtest/gtest.h>

#include "radiant/material/conductor_ior.h"
#include "radiant/material/fresnel.h"
#include "radiant/material/material.h"
#include "radiant/material/microfacet.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

using test::direction_at;
using test::integrate_about;

// The cosine-weighted integral of f(wo, .) over the upper hemisphere, in channel r, on a grid
// centred on `axis` (put it on the lobe's peak).
double reflected_fraction(const Bsdf& bsdf, Vec3 wo, Vec3 axis) {
  return integrate_about(axis, [&](Vec3 wi) { return wi.z > 0 ? double(eval(bsdf, wo, wi).r) * wi.z : 0.0; });
}

TEST(Lambert, IsRhoOverPiAndReflectsRho) {
  const Bsdf l = Lambert{Rgb(0.5f)};
  EXPECT_NEAR(eval(l, direction_at(10), direction_at(70, 130)).r, 0.159155f, 1e-6f);
  EXPECT_NEAR(reflected_fraction(l, direction_at(40), {0, 0, 1}), 0.5, 1e-4);
  EXPECT_FLOAT_EQ(albedo(l, direction_at(40)).r, 0.5f);
}

TEST(Fresnel, DielectricValuesForEta1_5) {
  EXPECT_NEAR(fresnel_dielectric(1, 1.5f), 0.04f, 1e-6f);
  const Polarized at60 = fresnel_dielectric_polarized(std::cos(radians(60)), 1.5f);
  EXPECT_NEAR(at60.s, 0.176571f, 1e-5f);
  EXPECT_NEAR(at60.p, 0.001802f, 1e-5f);
  EXPECT_NEAR(at60.average(), 0.089187f, 1e-5f);
  EXPECT_NEAR(fresnel_dielectric(std::cos(radians(80)), 1.5f), 0.3877f, 1e-4f);
}

TEST(Fresnel, BrewsterAngleReflectsNoParallelPolarisation) {
  const float brewster = std::atan(1.5f);
  EXPECT_NEAR(brewster / kPi * 180, 56.31f, 0.01f);
  EXPECT_LT(fresnel_dielectric_polarized(std::cos(brewster), 1.5f).p, 1e-10f);
  EXPECT_GT(fresnel_dielectric_polarized(std::cos(radians(50)), 1.5f).p, 1e-3f);
  EXPECT_GT(fresnel_dielectric_polarized(std::cos(radians(62)), 1.5f).p, 1e-3f);
}

TEST(Fresnel, TotalInternalReflectionBeyondTheCriticalAngleFromInside) {
  const float critical = std::asin(1 / 1.5f);
  EXPECT_NEAR(critical / kPi * 180, 41.81f, 0.01f);
  // From inside, cos_i < 0.
  EXPECT_LT(fresnel_dielectric(-std::cos(radians(41.7f)), 1.5f), 1);
  EXPECT_FLOAT_EQ(fresnel_dielectric(-std::cos(radians(41.9f)), 1.5f), 1);
  EXPECT_FLOAT_EQ(fresnel_dielectric(-std::cos(radians(70)), 1.5f), 1);
  // Seen from inside at normal incidence: the same 4% as from outside.
  EXPECT_NEAR(fresnel_dielectric(-1, 1.5f), 0.04f, 1e-6f);
}

TEST(Fresnel, ConductorAtNormalIncidence) {
  // R = ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2), and PHYSICS.md's gold samples.
  auto normal = [](float n, float k) { return fresnel_complex(1, {n, k}); };
  EXPECT_NEAR(normal(1.492f, 1.908f), 0.394f, 1e-3f);
  EXPECT_NEAR(normal(0.338f, 2.549f), 0.837f, 1e-3f);
  EXPECT_NEAR(normal(0.143f, 3.703f), 0.962f, 1e-3f);
  // k = 0 is a dielectric.
  EXPECT_NEAR(fresnel_complex(std::cos(radians(60)), {1.5f, 0}), 0.089187f, 1e-5f);
  // Grazing light is reflected entirely, by any metal.
  EXPECT_NEAR(fresnel_complex(0, {0.2f, 3.0f}), 1, 1e-5f);
}

TEST(Fresnel, GoldPresetReflectsTheMeasuredColour) {
  const ConductorIor gold = *find_conductor_ior("gold");
  const Rgb r = fresnel_conductor(1, gold.eta, gold.k);
  EXPECT_NEAR(r.r, 0.967f, 0.02f);
  EXPECT_NEAR(r.g, 0.803f, 0.02f);
  EXPECT_NEAR(r.b, 0.324f, 0.02f);
  // The smooth conductor reflects exactly that at normal incidence.
  const Bsdf smooth = Conductor{gold.eta, gold.k, 0};
  EXPECT_EQ(albedo(smooth, {0, 0, 1}), r);
  for (const char* metal : {"gold", "copper", "silver", "aluminium"}) {
    const ConductorIor c = *find_conductor_ior(metal);
    const Rgb rc = fresnel_conductor(1, c.eta, c.k);
    EXPECT_GT(rc.min_component(), 0.3f) << metal;
    EXPECT_LT(rc.max_component(), 1) << metal;
  }
}

TEST(Phong, ModifiedLobeAlbedoIsOneAtNormalIncidence) {
  for (float n : {1.0f, 10.0f, 100.0f}) {
    const Bsdf p = Phong{Rgb(0), Rgb(1), n};
    EXPECT_NEAR(reflected_fraction(p, {0, 0, 1}, {0, 0, 1}), 1.000, 1e-3) << "n = " << n;
    EXPECT_FLOAT_EQ(albedo(p, {0, 0, 1}).r, 1) << "n = " << n;
  }
}

TEST(Phong, AtSixtyDegreesPartOfTheLobeIsBelowTheHorizon) {
  const Bsdf p = Phong{Rgb(0), Rgb(1), 10};
  const Vec3 wo = direction_at(60);
  EXPECT_NEAR(reflected_fraction(p, wo, mirror_about_normal(wo)), 0.505, 1e-3);
  EXPECT_NEAR(albedo(p, wo).r, 0.505f, 0.01f);
}

TEST(Blinn, ExactNormalisationMakesTheAlbedoOneAtNormalIncidence) {
  for (float n : {1.0f, 10.0f, 100.0f}) {
    const Bsdf b = Blinn{Rgb(0), Rgb(1), n};
    EXPECT_NEAR(reflected_fraction(b, {0, 0, 1}, {0, 0, 1}), 1.000, 2e-3) << "n = " << n;
  }
  // The popular (n + 8) / (8 pi) is only an approximation: 1.59155 at n = 32, 4.6% too much.
  // At normal incidence h = normalize(z + wi), so n.h = cos(theta_i / 2), and with
  // u = cos(theta_i / 2) the lobe's cosine-weighted integral has the closed form
  //   I(n) = 2 pi int_0^(pi/2) cos^n(t/2) cos t sin t dt = 8 pi (n + 2^(-n/2)) / ((n + 2)(n + 4)).
  // The exact normalisation is 1 / I(n); the popular constant reflects (n + 8) / (8 pi) I(n),
  // 1.045752 at n = 32.
  const float n = 32;
  const Bsdf b = Blinn{Rgb(0), Rgb(1), n};
  const Vec3 normal{0, 0, 1};
  const double integral = 8 * M_PI * (n + std::exp2(-n / 2)) / ((n + 2) * (n + 4));
  const double popular = (n + 8) / (8 * M_PI);
  // The BSDF: its peak (wi = wo = normal, so n.h = 1) is the exact normalisation, its lobe
  // falls off as cos^n(theta_i / 2), and the popular constant in its place would reflect 4.6% more
  // than the BSDF does (the BSDF's own reflected fraction integrated on the grid: 1 to 2e-3).
  const double peak = eval(b, normal, normal).r;
  EXPECT_NEAR(peak * integral, 1, 1e-5);
  EXPECT_NEAR(popular / peak, 1.045752, 1e-5);
  for (float t : {10.0f, 30.0f, 60.0f, 85.0f}) {
    const double falloff = std::pow(std::cos(double(radians(t)) / 2), double(n));
    EXPECT_NEAR(eval(b, normal, direction_at(t)).r / peak / falloff, 1, 1e-4) << t << " degrees";
  }
  const double reflected = reflected_fraction(b, normal, normal);
  EXPECT_NEAR(reflected, 1, 2e-3);
  EXPECT_NEAR(reflected * popular / peak, 1.045752, 2e-3);
}

TEST(Blinn, AsANormalDistributionItIntegratesToOneOverProjectedHalfVectors) {
  for (float n : {1.0f, 32.0f, 200.0f}) {
    const double d = integrate_about({0, 0, 1}, [&](Vec3 h) {
      return h.z > 0 ? (n + 2) / (2 * M_PI) * std::pow(double(h.z), double(n)) * h.z : 0.0;
    });
    EXPECT_NEAR(d, 1, 1e-4) << "n = " << n;
  }
}

TEST(Ggx, DistributionIsNormalisedAndItsVisibleNormalsTooForEveryAlpha) {
  for (float alpha : {0.02f, 0.3f, 1.0f}) {
    const Ggx g{alpha};
    const double projected = integrate_about({0, 0, 1}, [&](Vec3 h) { return double(g.D(h)) * h.z; }, 4096, 64, M_PI / 2);
    EXPECT_NEAR(projected, 1, 2e-3) << "alpha = " << alpha;
    const Vec3 wo = direction_at(70);
    const double visible = integrate_about({0, 0, 1}, [&](Vec3 h) { return double(g.visible_pdf(wo, h)); }, 4096, 128, M_PI / 2);
    EXPECT_NEAR(visible, 1, 3e-3) << "alpha = " << alpha;
  }
}

TEST(OrenNayar, CoefficientsAndFactorsForSigmaTwentyDegrees) {
  const OrenNayar on{Rgb(1), radians(20)};
  EXPECT_NEAR(on.a(), 0.865168f, 1e-5f);
  EXPECT_NEAR(on.b(), 0.258824f, 1e-5f);
  // In the plane of incidence, on the same side (phi_i = phi_o): cos(phi_i - phi_o) = 1.
  EXPECT_NEAR(on.factor(direction_at(45), direction_at(45)), 1.048184f, 1e-5f);
  EXPECT_NEAR(on.factor(direction_at(30), direction_at(60)), 0.994580f, 1e-5f);
  EXPECT_NEAR(eval(Bsdf(on), direction_at(30), direction_at(60)).r, 0.994580f / kPi, 1e-6f);
  // Opposite azimuths (forward scattering) lose the B term.
  EXPECT_NEAR(on.factor(direction_at(30), direction_at(60, 180)), 0.865168f, 1e-5f);
}

TEST(OrenNayar, SigmaZeroIsLambert) {
  const Bsdf on = OrenNayar{{0.3f, 0.5f, 0.7f}, 0};
  const Bsdf l = Lambert{{0.3f, 0.5f, 0.7f}};
  for (float t : {0.0f, 20.0f, 50.0f, 85.0f})
    for (float s : {5.0f, 45.0f, 80.0f}) {
      EXPECT_EQ(eval(on, direction_at(t), direction_at(s, 30)), eval(l, direction_at(t), direction_at(s, 30)));
    }
  EXPECT_EQ(albedo(on, direction_at(60)), Rgb(0.3f, 0.5f, 0.7f));
}

TEST(Lunar, FullMoonIsFlatWhereALambertianSphereDarkensToTheLimb) {
  // Light and viewer in the same direction; at normalised disk radius r the surface normal is
  // tilted by asin r from them, so mu_i = mu_o = sqrt(1 - r^2). Radiance = f mu_i E.
  const Bsdf moon = Lunar{Rgb(0.8f)};
  const Bsdf lambert = Lambert{Rgb(0.8f)};
  auto radiance = [](const Bsdf& b, float r) {
    const Vec3 w{r, 0, std::sqrt(1 - r * r)};
    return eval(b, w, w).r * w.z;
  };
  const float moon_centre = radiance(moon, 0), lambert_centre = radiance(lambert, 0);
  EXPECT_NEAR(moon_centre, 0.8f / (8 * kPi), 1e-6f);
  for (float r : {0.2f, 0.5f, 0.8f, 0.95f, 0.99f}) {
    EXPECT_NEAR(radiance(moon, r) / moon_centre, 1, 1e-5f) << "r = " << r;
    EXPECT_NEAR(radiance(lambert, r) / lambert_centre, std::sqrt(1 - r * r), 1e-5f) << "r = " << r;
  }
  EXPECT_NEAR(radiance(lambert, 0.8f) / lambert_centre, 0.6f, 1e-5f);
}

TEST(Lunar, LommelSeeligerAlbedoClosedFormMatchesTheIntegral) {
  const Bsdf ls = Lunar{Rgb(1)};
  for (float t : {0.0f, 40.0f, 75.0f, 89.0f}) {
    const Vec3 wo = direction_at(t);
    EXPECT_NEAR(albedo(ls, wo).r, reflected_fraction(ls, wo, {0, 0, 1}), 1e-4) << t << " degrees";
  }
  EXPECT_NEAR(albedo(ls, {0, 0, 1}).r, 0.5f * (1 - std::log(2.0f)), 1e-6f);
}

TEST(Lunar, HapkeReducesToLommelSeeligerWithoutSurgeOrMultipleScattering) {
  // w -> 0 makes H = 1 (no multiple scattering); B0 = 0 removes the surge. Relative to w.
  const Lunar ls{Rgb(1e-4f)}, hapke{Rgb(1e-4f), true, 0, 0.06f};
  for (float t : {10.0f, 50.0f, 80.0f})
    EXPECT_NEAR(hapke.eval(direction_at(t), direction_at(30, 70)).r / ls.eval(direction_at(t), direction_at(30, 70)).r, 1, 1e-3f);
  // The surge brightens exact opposition by 1 + B0 over single scattering.
  const Lunar surge{Rgb(1e-4f), true, 0.8f, 0.06f};
  const Vec3 w = direction_at(40);
  EXPECT_NEAR(surge.eval(w, w).r / ls.eval(w, w).r, 1.8f, 1e-3f);
  EXPECT_LT(surge.eval(w, direction_at(40, 180)).r / ls.eval(w, direction_at(40, 180)).r, 1.1f);
}

}  // namespace
}  // namespace radiant
