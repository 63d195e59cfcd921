// Sampling of the principled BSDF (material/principled.h): chi-square of sample() against pdf()
// for parameter sets from broad to sharp, outside and (with spec_trans) inside; every sample's
// value is f |cos| / pdf; reflection is reciprocal and refraction reciprocal with the radiance
// scaling; the back is black when nothing is transmitted.

#include "radiant/material/principled.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "chi_square.h"
#include "radiant/math/rng.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

Vec3 inside(Vec3 w) { return {w.x, w.y, -w.z}; }

struct Case {
  std::string name;
  Principled model;
  int sub = 12;              // the chi-square's integration cells per bin and axis
  bool from_inside = false;  // also test wo below the surface
};

std::vector<Case> cases() {
  Principled all;  // every lobe on
  all.base_color = {0.8f, 0.5f, 0.3f};
  all.roughness = 0.4f, all.anisotropy = 0.5f, all.metallic = 0.3f, all.spec_trans = 0.4f;
  all.spec_tint = 0.5f, all.sheen = 1, all.sheen_tint = 0.5f, all.clearcoat = 1, all.clearcoat_gloss = 0.5f;
  all.flatness = 0.5f;
  Principled metal;
  metal.base_color = {0.9f, 0.6f, 0.3f}, metal.metallic = 1, metal.roughness = 0.05f;
  Principled brushed;
  brushed.roughness = 0.4f, brushed.anisotropy = 0.8f, brushed.metallic = 0.5f;
  Principled glass;
  glass.base_color = Rgb(1), glass.spec_trans = 1, glass.roughness = 0.1f;
  Principled frosted = glass;
  frosted.roughness = 0.6f, frosted.eta = 1.33f;
  Principled coat;
  coat.clearcoat = 1, coat.clearcoat_gloss = 1;
  Principled plain;  // Mitsuba's defaults: diffuse and a dielectric specular of roughness 0.5
  return {{"defaults", plain},
          {"all_lobes", all, 40, true},
          {"metallic_1_roughness_0.05", metal, 200},
          {"anisotropic_0.8", brushed, 40},
          {"spec_trans_1_roughness_0.1", glass, 200, true},
          {"spec_trans_1_roughness_0.6_eta_1.33", frosted, 40, true},
          {"clearcoat_1_gloss_1", coat, 200}};
}

// Sharp lobes need the pdf integrated finely: roughness 0.05 and 0.1 are GGX alphas 0.0025 and
// 0.01, and gloss 1 a GTR1 alpha of 0.001, whose peaks are a few milliradians wide; `sub` = 200
// resolves them to about a third of their width (40 does not: those cases fail with it). They
// cost 25 times the others' integration, so they run at 45 degrees only (at 85 a reflected lobe
// narrows by another 4 cos(85) and is not resolved even so). The pole is left out: a lobe centred on it falls in the first ring of cells,
// which spans 7 degrees at sub = 40 (the refracted lobe at IOR 1.33 is a quarter of the
// microfacets' spread), and no sub resolves it there.
TEST(Principled, SamplesFollowThePdf) {
  const float angles[] = {20, 45, 70, 85};
  int tests = 0;
  for (const auto& c : cases()) tests += (c.sub > 40 ? 1 : int(std::size(angles))) * (c.from_inside ? 2 : 1);
  const double threshold = 0.01 / tests;  // Bonferroni
  std::uint64_t seed = 1;
  for (const auto& c : cases())
    for (const float theta : angles)
      for (const bool below : {false, true}) {
        if ((below && !c.from_inside) || (c.sub > 40 && theta != 45)) continue;
        const Vec3 up = test::direction_at(theta, 30);
        const Vec3 wo = below ? inside(up) : up;
        const auto r = test::chi_square_test(c.model, c.model, wo, 300000, seed++, c.sub);
        const std::string where = c.name + " at " + std::to_string(theta) + (below ? " inside" : "");
        EXPECT_GT(r.p_value, threshold) << where << ": " << r.describe();
        EXPECT_FALSE(r.sample_where_pdf_is_zero) << where;
        EXPECT_NEAR(r.pdf_integral, r.non_delta_fraction, 0.01) << where;
        EXPECT_GT(r.non_delta_fraction, 0.5) << where;
      }
}

TEST(Principled, SampleValueIsEvalTimesCosOverPdf) {
  Rng rng(3);
  for (const auto& c : cases())
    for (const float theta : {10.0f, 50.0f, 80.0f})
      for (const bool below : {false, true}) {
        if (below && !c.from_inside) continue;
        const Vec3 wo = below ? inside(test::direction_at(theta, 70)) : test::direction_at(theta, 70);
        int valid = 0;
        for (int k = 0; k < 4000; ++k) {
          const BsdfSample s = c.model.sample(wo, rng.next_float(), rng.next_vec2());
          if (!s.valid()) continue;
          ++valid;
          const float p = c.model.pdf(wo, s.wi);
          ASSERT_NEAR(s.pdf, p, 1e-4f * p) << c.name;
          const Rgb expected = c.model.eval(wo, s.wi) * (std::abs(s.wi.z) / p);
          for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(s.value[ch], expected[ch], 1e-4f * std::max(1.0f, expected[ch])) << c.name;
          ASSERT_EQ((s.flags & kBsdfTransmission) != 0, s.wi.z * wo.z < 0) << c.name;
        }
        EXPECT_GT(valid, 2000) << c.name << " at " << theta;
      }
}

// Reflection outside is reciprocal (every lobe is symmetric in wo and wi: the diffuse and retro
// terms in their two Schlick weights, sheen and the Fresnel terms through h). Refraction is
// reciprocal after the radiance scaling: f(a, b) n(b)^2 = f(b, a) n(a)^2.
TEST(Principled, IsReciprocal) {
  std::mt19937 rng(5);
  const Principled all = cases()[1].model;
  int refractions = 0;
  for (int k = 0; k < 3000; ++k) {
    Vec3 a = test::random_upper_direction(rng), b = test::random_upper_direction(rng);
    const bool through = k % 2 == 1;
    if (through) b = inside(b);
    const float na = 1, nb = through ? all.eta : 1;
    const Rgb ab = all.eval(a, b) * (nb * nb), ba = all.eval(b, a) * (na * na);
    if (through && ab.g > 0) ++refractions;
    for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(ab[ch], ba[ch], 2e-4f * std::max(1.0f, ab[ch])) << k;
  }
  EXPECT_GT(refractions, 300);
}

// Without spec_trans Mitsuba's principled is one-sided: from below it neither reflects nor
// samples, and it asks for the viewer's frame (no transmission flag). With it, the flag is set
// and the inside reflects and refracts.
TEST(Principled, IsBlackFromBelowUnlessItTransmits) {
  Principled opaque;
  opaque.clearcoat = 1, opaque.sheen = 1, opaque.metallic = 0.5f;
  EXPECT_EQ(opaque.flags() & kBsdfTransmission, 0);
  Principled clear = opaque;
  clear.spec_trans = 0.5f;
  EXPECT_NE(clear.flags() & kBsdfTransmission, 0);
  std::mt19937 rng(9);
  Rng u(4);
  int inside_lit = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec3 wo = inside(test::random_upper_direction(rng));
    Vec3 wi = test::random_upper_direction(rng);
    if (k % 2) wi = inside(wi);
    EXPECT_TRUE(opaque.eval(wo, wi).is_black());
    EXPECT_EQ(opaque.pdf(wo, wi), 0);
    EXPECT_FALSE(opaque.sample(wo, u.next_float(), u.next_vec2()).valid());
    if (clear.eval(wo, wi).g > 0) ++inside_lit;
  }
  EXPECT_GT(inside_lit, 100);
  EXPECT_TRUE(opaque.albedo(inside(test::direction_at(30))).is_black());
  // A metal that transmits (metallic 1 zeroes the transmissive weight) is black inside too.
  Principled metal = clear;
  metal.metallic = 1;
  EXPECT_FALSE(metal.sample(inside(test::direction_at(30)), 0.5f, {0.3f, 0.6f}).valid());
}

// The anisotropic() query that makes the renderers build a tangent frame.
TEST(Principled, IsAnisotropicOnlyWithAnisotropy) {
  Principled p;
  EXPECT_FALSE(p.anisotropic());
  p.anisotropy = 0.5f;
  EXPECT_TRUE(p.anisotropic());
  p.roughness = 0.01f;  // both alphas clamp to 1e-3
  EXPECT_FALSE(p.anisotropic());
}

}  // namespace
}  // namespace radiant
