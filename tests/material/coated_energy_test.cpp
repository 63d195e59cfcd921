// Coated diffuse and coated conductor (material/layered.h): energy (white furnace, and the
// light a clear coat keeps that Plastic drops), the limits that reduce the stack to one
// existing model, closed forms for smooth coats, and reciprocity.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coated_cases.h"
#include "radiant/material/conductor.h"
#include "radiant/material/fresnel.h"
#include "radiant/material/lambert.h"
#include "radiant/material/plastic.h"
#include "radiant/material/rough_dielectric.h"
#include "radiant/math/rng.h"
#include "radiant/math/sampling.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

using test::coated_diffuse;
using test::coated_metal;

// The directional albedo by sample() alone: the mean of its values, delta samples included.
template <class Model>
Rgb sampled_albedo(const Model& m, Vec3 wo, int n = 200000, std::uint64_t seed = 9) {
  Rng rng(seed);
  Rgb sum(0);
  for (int i = 0; i < n; ++i) {
    const BsdfSample s = m.sample(wo, rng.next_float(), rng.next_vec2());
    if (s.valid()) sum += s.value;
  }
  return sum / float(n);
}

CoatedConductor white_metal(float coat_alpha, float metal_alpha) {
  CoatedConductor c = coated_metal(coat_alpha, metal_alpha, 1e-6f);
  c.conductor = CoatedConductor::from_reflectance(Rgb(1), metal_alpha);
  return c;
}

// White furnace: white bases (reflectance 1; the whitest metal pbrt's "reflectance" allows),
// clear or non-absorbing white media, never more than 1.
TEST(CoatedEnergy, WhiteFurnaceNeverExceedsOne) {
  std::vector<test::CoatedCase> white = {
      {"clear smooth coat", coated_diffuse(0, Rgb(1), 1e-6f)},
      {"clear coat 0.05", coated_diffuse(0.05f, Rgb(1), 1e-6f)},
      {"clear coat 0.3", coated_diffuse(0.3f, Rgb(1), 1e-6f)},
      {"clear coat 0.8", coated_diffuse(0.8f, Rgb(1), 1e-6f)},
      {"white medium, forward", coated_diffuse(0, Rgb(1), 1.0f, Rgb(1), 0.6f)},
      {"white medium, backward, coat 0.3", coated_diffuse(0.3f, Rgb(1), 1.0f, Rgb(1), -0.5f)},
      {"white metal 0.2, smooth coat", white_metal(0, 0.2f)},
      {"white metal 0.05, coat 0.3", white_metal(0.3f, 0.05f)},
      {"white smooth metal, coat 0.2", white_metal(0.2f, 0)},
  };
  for (auto& c : white) {
    std::visit([](auto& m) { m.max_depth = 100; }, c.model);
    for (const float theta : {0.0f, 45.0f, 80.0f}) {
      const Rgb a = std::visit([&](const auto& m) { return sampled_albedo(m, test::direction_at(theta)); }, c.model);
      EXPECT_LE(a.max_component(), 1.005f) << c.name << " at " << theta;
    }
  }
}

// A white Lambert base under a clear coat loses nothing: whatever the coat reflects back down
// the base returns, until it leaves (max_depth 250, so truncation loses < 1e-6). Plastic drops
// that light; at normal incidence it keeps only about 0.91. A rough coat loses what
// single-scattering GGX loses at each meeting with it, which adds up over the internal
// reflections (about 30% at alpha 0.3; see the photon walk below).
TEST(CoatedEnergy, AClearCoatOverAWhiteBaseKeepsTheLightPlasticLoses) {
  for (const float theta : {0.0f, 50.0f, 75.0f}) {
    const Vec3 wo = test::direction_at(theta);
    CoatedDiffuse smooth = coated_diffuse(0, Rgb(1), 1e-6f), rough = coated_diffuse(0.3f, Rgb(1), 1e-6f),
                  medium = coated_diffuse(0, Rgb(1), 2.0f, Rgb(1), 0.3f);
    smooth.max_depth = rough.max_depth = medium.max_depth = 250;
    EXPECT_NEAR(sampled_albedo(smooth, wo).g, 1, 0.003) << theta;
    EXPECT_NEAR(sampled_albedo(medium, wo).g, 1, 0.005) << theta;
    EXPECT_LT(sampled_albedo(rough, wo).g, 1.003f) << theta;
    if (theta == 0) {
      EXPECT_LT(estimate_albedo_uncached(Plastic{Rgb(1), 0, 1.5f}, wo, 65536).g, 0.93f);
    }
  }
}

// pbrt's default depth (10) truncates the walk: the same white stack then keeps less, and
// more of it at grazing angles where the coat reflects more back down.
TEST(CoatedEnergy, TheDefaultDepthLosesALittle) {
  const CoatedDiffuse c = coated_diffuse(0, Rgb(1), 1e-6f);
  const float a = sampled_albedo(c, test::direction_at(30)).g;
  EXPECT_LT(a, 0.99f);
  EXPECT_GT(a, 0.85f);
}

// Smooth coat over Lambert rho, nothing absorbed between them: light enters with 1 - R(mu_o),
// and diffuse light meeting the coat from inside leaves with 1 - Fi, Fi = 2 int F_in(mu) mu dmu,
// the rest going back down still diffuse:
//   A(mu_o) = R(mu_o) + (1 - R(mu_o)) rho (1 - Fi) / (1 - rho Fi).
TEST(CoatedEnergy, SmoothCoatOverLambertMatchesTheClosedForm) {
  for (const float eta : {1.5f, 1.33f})
    for (const float rho : {0.8f, 0.3f}) {
      double fi = 0;
      const int steps = 200000;
      for (int i = 0; i < steps; ++i) {
        const double mu = (i + 0.5) / steps;
        fi += 2 * fresnel_dielectric(-float(mu), eta) * mu / steps;
      }
      CoatedDiffuse c = coated_diffuse(0, Rgb(rho), 1e-7f);
      c.eta = eta;
      c.max_depth = 250;
      for (const float theta : {0.0f, 40.0f, 70.0f}) {
        const Vec3 wo = test::direction_at(theta);
        const double r = fresnel_dielectric(wo.z, eta);
        const double expected = r + (1 - r) * rho * (1 - fi) / (1 - rho * fi);
        EXPECT_NEAR(sampled_albedo(c, wo, 400000).g, expected, 0.004 * expected) << eta << " " << rho << " at " << theta;
      }
    }
}

// Smooth coat over a smooth metal: all light leaves in the mirror direction. Inside, the ray
// at mu_t = cos theta_t meets the metal with Fc (its IOR over the coat's), crosses the slab
// with tau = exp(-thickness / mu_t) each way, and the coat reflects R of it back:
//   A = R + (1 - R)^2 Fc tau^2 / (1 - R Fc tau^2), per channel.
TEST(CoatedEnergy, SmoothCoatOverSmoothMetalMatchesTheClosedForm) {
  for (const float thickness : {0.0f, 0.3f})
    for (const float theta : {0.0f, 45.0f, 75.0f}) {
      CoatedConductor c = coated_metal(0, 0, thickness);
      c.max_depth = 250;
      const Vec3 wo = test::direction_at(theta);
      const float r = fresnel_dielectric(wo.z, c.interface_eta);
      const float sin_t = std::sqrt(1 - wo.z * wo.z) / c.interface_eta, mu_t = std::sqrt(1 - sin_t * sin_t);
      const float tau = std::exp(-thickness / mu_t);
      const Rgb fc = fresnel_conductor(mu_t, c.conductor.eta / c.interface_eta, c.conductor.k / c.interface_eta);
      const Rgb a = sampled_albedo(c, wo);
      for (int ch = 0; ch < 3; ++ch) {
        const float expected = r + (1 - r) * (1 - r) * fc[ch] * tau * tau / (1 - r * fc[ch] * tau * tau);
        EXPECT_NEAR(a[ch], expected, 0.004f * expected) << thickness << " at " << theta << ", channel " << ch;
      }
      EXPECT_EQ(c.flags(), kBsdfSpecular | kBsdfReflection);  // a delta lobe, nothing for eval
      EXPECT_EQ(c.eval(wo, mirror_about_normal(wo)), Rgb(0));
    }
}

// An independent walk, written here from RoughDielectric and Lambert alone, of light through
// a rough coat over a white Lambert base with nothing between them: the coat's sample() from
// wo, then the base's cosine bounce and the coat's sample() from inside until it lets the
// light out. Its mean weight is the directional albedo, against the layered model's.
float photon_walk_albedo(float alpha, Vec3 wo, int n) {
  const RoughDielectric coat{1.5f, alpha};
  Rng rng(77);
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    BsdfSample s = coat.sample(wo, rng.next_float(), rng.next_vec2());
    if (!s.valid()) continue;
    float weight = s.value.g;
    for (int bounce = 0; bounce < 200 && s.wi.z < 0; ++bounce) {
      const Vec3 up = sample_cosine_hemisphere(rng.next_vec2());  // white Lambert: weight 1
      s = coat.sample(-up, rng.next_float(), rng.next_vec2());
      if (!s.valid()) break;
      weight *= s.value.g;
    }
    if (s.valid() && s.wi.z > 0) sum += weight;
  }
  return float(sum / n);
}
TEST(CoatedEnergy, RoughCoatOverWhiteLambertMatchesAPlainPhotonWalk) {
  for (const float alpha : {0.1f, 0.3f, 0.7f})
    for (const float theta : {0.0f, 60.0f}) {
      CoatedDiffuse c = coated_diffuse(alpha, Rgb(1), 1e-7f);
      c.max_depth = 250;
      const Vec3 wo = test::direction_at(theta);
      const float expected = photon_walk_albedo(alpha, wo, 400000);
      EXPECT_NEAR(sampled_albedo(c, wo, 400000).g, expected, 0.006f * expected) << alpha << " at " << theta;
    }
}

// A thick absorbing slab (albedo 0) swallows everything the coat lets in: what is left is the
// bare coat, RoughDielectric's reflection (rough) or Fresnel's R (smooth).
TEST(CoatedEnergy, AThickAbsorbingSlabLeavesTheBareCoat) {
  std::mt19937 dirs(4);
  const CoatedDiffuse rough = coated_diffuse(0.3f, Rgb(0.8f), 40), smooth = coated_diffuse(0, Rgb(0.8f), 40);
  const RoughDielectric bare{1.5f, 0.3f};
  for (int i = 0; i < 300; ++i) {
    const Vec3 wo = test::random_upper_direction(dirs), wi = test::random_upper_direction(dirs);
    const float f = rough.eval(wo, wi).g, b = bare.eval(wo, wi).g;
    ASSERT_NEAR(f, b, 1e-5f * b + 1e-7f) << i;
    // (pdf() is not the bare coat's: sampling ignores absorption, as pbrt's does; walks
    // into the slab are drawn and come back with almost no weight.)
  }
  for (const float theta : {0.0f, 60.0f, 85.0f}) {
    const Vec3 wo = test::direction_at(theta);
    EXPECT_NEAR(estimate_albedo_uncached(smooth, wo, 65536).g, fresnel_dielectric(wo.z, 1.5f), 2e-4f) << theta;  // low discrepancy: no binomial noise
  }
}

// An index-matched coat (eta 1; pbrt takes it as smooth whatever its roughness) does nothing
// but carry the slab: the base's own f, dimmed by exp(-thickness / mu) on the way in and out.
// With no thickness, the bare base.
TEST(CoatedEnergy, AnIndexMatchedCoatIsTheBareBaseThroughTheSlab) {
  std::mt19937 dirs(8);
  for (const float thickness : {0.2f, 1e-7f}) {
    CoatedDiffuse d = coated_diffuse(0.3f, {0.7f, 0.5f, 0.2f}, thickness);
    d.eta = 1;
    CoatedConductor m = coated_metal(0.3f, 0.25f, thickness);
    m.interface_eta = 1;
    const Lambert lambert{{0.7f, 0.5f, 0.2f}};
    const Conductor metal = m.conductor;
    for (int i = 0; i < 300; ++i) {
      const Vec3 wo = test::random_upper_direction(dirs), wi = test::random_upper_direction(dirs);
      const float dim = std::exp(-thickness / wo.z - thickness / wi.z);
      const Rgb fd = d.eval(wo, wi), ld = lambert.eval(wo, wi) * dim;
      const Rgb fm = m.eval(wo, wi), lm = metal.eval(wo, wi) * dim;
      for (int ch = 0; ch < 3; ++ch) {
        ASSERT_NEAR(fd[ch], ld[ch], 1e-3f * ld[ch]) << i;  // exp of slightly rounded cosines
        ASSERT_NEAR(fm[ch], lm[ch], 1e-3f * lm[ch] + 1e-7f) << i;
      }
    }
    if (thickness > 1e-6f) continue;
    for (const float theta : {0.0f, 50.0f}) {
        const Vec3 wo = test::direction_at(theta);
        EXPECT_NEAR(sampled_albedo(d, wo).g, 0.5f, 1e-4f) << theta;
        EXPECT_NEAR(sampled_albedo(m, wo).g, estimate_albedo_uncached(metal, wo, 200000).g, 0.005f) << theta;
      }
  }
}

// Between two directions outside, the stack is reciprocal: each walk's estimate is not, but
// their mean is (4000 walks a call, relative noise about 1.2%).
TEST(CoatedEnergy, IsReciprocalInTheMean) {
  const std::vector<test::CoatedCase> cases = {
      {"diffuse, coat 0.3, medium", coated_diffuse(0.3f, Rgb(0.7f), 0.3f, Rgb(0.8f), 0.4f)},
      {"diffuse, smooth coat", coated_diffuse(0, Rgb(0.7f))},
      {"metal 0.3, coat 0.2", coated_metal(0.2f, 0.3f)},
  };
  std::mt19937 dirs(12);
  for (const auto& c : cases)
    for (int i = 0; i < 6; ++i) {
      const Vec3 a = test::random_upper_direction(dirs), b = test::random_upper_direction(dirs);
      auto mean_f = [&](Vec3 wo, Vec3 wi) {
        return std::visit([&](const auto& m) {
          auto l = m.layers();
          l.samples = 4000;
          return l.eval(wo, wi).g;
        }, c.model);
      };
      const float ab = mean_f(a, b), ba = mean_f(b, a);
      EXPECT_NEAR(ab, ba, 0.05f * std::max(ab, ba)) << c.name << " pair " << i;
    }
}

}  // namespace
}  // namespace radiant
