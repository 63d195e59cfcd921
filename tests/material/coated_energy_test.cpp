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

// The directional albedo by sample() alone (the mean of its values, delta samples included)
// and the standard error of that mean, per channel: the tolerances below are multiples of it
// (4.5 standard errors), so a few ten thousand walks make a test as sharp as it needs to be.
struct Albedo {
  Rgb mean, se;
};
template <class Model>
Albedo sampled_albedo(const Model& m, Vec3 wo, int n = 20000, std::uint64_t seed = 9) {
  Rng rng(seed);
  double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const BsdfSample s = m.sample(wo, rng.next_float(), rng.next_vec2());
    if (!s.valid()) continue;
    for (int c = 0; c < 3; ++c) sum[c] += s.value[c], sum2[c] += double(s.value[c]) * s.value[c];
  }
  float mean[3], se[3];
  for (int c = 0; c < 3; ++c) {
    mean[c] = float(sum[c] / n);
    se[c] = float(std::sqrt(std::max(0.0, sum2[c] / n - sum[c] / n * (sum[c] / n)) / n));
  }
  return {{mean[0], mean[1], mean[2]}, {se[0], se[1], se[2]}};
}
constexpr float kSigmas = 4.5f;

CoatedConductor white_metal(float coat_alpha, float metal_alpha) {
  CoatedConductor c = coated_metal(coat_alpha, metal_alpha, 1e-6f);
  c.conductor = CoatedConductor::from_reflectance(Rgb(1), metal_alpha);
  return c;
}

// White furnace: white bases (reflectance 1; the whitest metal pbrt's "reflectance" allows),
// clear or non-absorbing white media, never more than 1.
// One configuration per way a walk can gain energy by mistake (the smooth and the rough
// coat's refraction, a scattering medium, a metal base, a mirror under a rough coat), at
// normal and grazing incidence, where the coat's Fresnel weights differ most.
TEST(CoatedEnergy, WhiteFurnaceNeverExceedsOne) {
  std::vector<test::CoatedCase> white = {
      {"clear smooth coat", coated_diffuse(0, Rgb(1), 1e-6f)},
      {"clear coat 0.3", coated_diffuse(0.3f, Rgb(1), 1e-6f)},
      {"white medium, backward, coat 0.3", coated_diffuse(0.3f, Rgb(1), 1.0f, Rgb(1), -0.5f)},
      {"white metal 0.2, smooth coat", white_metal(0, 0.2f)},
      {"white smooth metal, coat 0.2", white_metal(0.2f, 0)},
  };
  for (auto& c : white) {
    std::visit([](auto& m) { m.max_depth = 100; }, c.model);
    for (const float theta : {0.0f, 80.0f}) {
      const Albedo a = std::visit([&](const auto& m) { return sampled_albedo(m, test::direction_at(theta)); }, c.model);
      for (int ch = 0; ch < 3; ++ch) EXPECT_LE(a.mean[ch], 1 + kSigmas * a.se[ch] + 1e-4f) << c.name << " at " << theta;
    }
  }
}

// A white Lambert base under a clear coat loses nothing: whatever the coat reflects back down
// the base returns, until it leaves (max_depth 250, so truncation loses < 1e-6). Plastic drops
// that light; at normal incidence it keeps only about 0.91. (A rough coat loses what
// single-scattering GGX loses at each meeting with it, about 30% at alpha 0.3: the furnace
// test bounds it, the photon walk below checks its value.) A white medium (thickness 2)
// loses nothing either.
TEST(CoatedEnergy, AClearCoatOverAWhiteBaseKeepsTheLightPlasticLoses) {
  for (const float theta : {0.0f, 75.0f}) {
    const Vec3 wo = test::direction_at(theta);
    CoatedDiffuse smooth = coated_diffuse(0, Rgb(1), 1e-6f), medium = coated_diffuse(0, Rgb(1), 2.0f, Rgb(1), 0.3f);
    smooth.max_depth = medium.max_depth = 250;
    // Every walk that leaves weighs 1, so the standard error is that of the few walks cut
    // off at max_depth (their loss is the whole deviation from 1).
    const Albedo s = sampled_albedo(smooth, wo, 5000), m = sampled_albedo(medium, wo, 5000);
    EXPECT_NEAR(s.mean.g, 1, kSigmas * s.se.g + 1e-4f) << theta;
    EXPECT_NEAR(m.mean.g, 1, kSigmas * m.se.g + 1e-4f) << theta;
    if (theta == 0) {
      EXPECT_LT(estimate_albedo_uncached(Plastic{Rgb(1), 0, 1.5f}, wo, 65536).g, 0.93f);
    }
  }
}

// Smooth coat over Lambert rho, nothing absorbed between them: light enters with 1 - R(mu_o),
// and diffuse light meeting the coat from inside leaves with 1 - Fi, Fi = 2 int F_in(mu) mu dmu,
// the rest going back down still diffuse. A walk of k bounces off the base takes 2k events
// (base, coat), so max_depth D keeps k <= D / 2 of the geometric series:
//   A(mu_o) = R(mu_o) + (1 - R(mu_o)) rho (1 - Fi) sum_{k < D/2} (rho Fi)^k.
// Exact at every depth, so the walks can stay short (pbrt's default 10, and 24) and the
// depth's meaning is tested along with the energy.
TEST(CoatedEnergy, SmoothCoatOverLambertMatchesTheClosedForm) {
  struct Case {
    float eta, rho;
    int depth;
  };
  for (const Case k : {Case{1.5f, 0.8f, 10}, Case{1.33f, 0.3f, 24}, Case{1.5f, 1.0f, 24}}) {
      const float eta = k.eta, rho = k.rho;
      double fi = 0;
      const int steps = 200000;
      for (int i = 0; i < steps; ++i) {
        const double mu = (i + 0.5) / steps;
        fi += 2 * fresnel_dielectric(-float(mu), eta) * mu / steps;
      }
      CoatedDiffuse c = coated_diffuse(0, Rgb(rho), 1e-7f);
      c.eta = eta;
      c.max_depth = static_cast<std::uint8_t>(k.depth);
      double series = 0;
      for (int b = 0; b < k.depth / 2; ++b) series += std::pow(rho * fi, b);
      for (const float theta : {0.0f, 70.0f}) {
        const Vec3 wo = test::direction_at(theta);
        const double r = fresnel_dielectric(wo.z, eta);
        const double expected = r + (1 - r) * rho * (1 - fi) * series;
        const Albedo a = sampled_albedo(c, wo);
        EXPECT_NEAR(a.mean.g, expected, kSigmas * a.se.g + 1e-4 * expected) << eta << " " << rho << " at " << theta;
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
      const Albedo a = sampled_albedo(c, wo);
      for (int ch = 0; ch < 3; ++ch) {
        const float expected = r + (1 - r) * (1 - r) * fc[ch] * tau * tau / (1 - r * fc[ch] * tau * tau);
        EXPECT_NEAR(a.mean[ch], expected, kSigmas * a.se[ch] + 1e-4f * expected) << thickness << " at " << theta << ", channel " << ch;
      }
      EXPECT_EQ(c.flags(), kBsdfSpecular | kBsdfReflection);  // a delta lobe, nothing for eval
      EXPECT_EQ(c.eval(wo, mirror_about_normal(wo)), Rgb(0));
    }
}

// An independent walk, written here from RoughDielectric and Lambert alone, of light through
// a rough coat over a white Lambert base with nothing between them: the coat's sample() from
// wo, then the base's cosine bounce and the coat's sample() from inside until it lets the
// light out. Its mean weight is the directional albedo, against the layered model's.
// At most `bounces` bounces off the base: the layered walk of max_depth 2 * bounces events
// is cut off at the same point (each bounce is two events, base and coat), so the two agree
// exactly and both walks can stay short.
Albedo photon_walk_albedo(float alpha, Vec3 wo, int n, int bounces) {
  const RoughDielectric coat{1.5f, alpha};
  Rng rng(77);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    BsdfSample s = coat.sample(wo, rng.next_float(), rng.next_vec2());
    if (!s.valid()) continue;
    float weight = s.value.g;
    for (int bounce = 0; bounce < bounces && s.wi.z < 0; ++bounce) {
      const Vec3 up = sample_cosine_hemisphere(rng.next_vec2());  // white Lambert: weight 1
      s = coat.sample(-up, rng.next_float(), rng.next_vec2());
      if (!s.valid()) break;
      weight *= s.value.g;
    }
    if (s.valid() && s.wi.z > 0) sum += weight, sum2 += double(weight) * weight;
  }
  const double mean = sum / n;
  return {Rgb(float(mean)), Rgb(float(std::sqrt((sum2 / n - mean * mean) / n)))};
}
TEST(CoatedEnergy, RoughCoatOverWhiteLambertMatchesAPlainPhotonWalk) {
  // One angle per roughness: the walks differ in the coat's lobes, not in wo.
  const std::pair<float, float> cases[] = {{0.1f, 60.0f}, {0.3f, 0.0f}, {0.7f, 30.0f}};
  for (const auto& [alpha, theta] : cases) {
    CoatedDiffuse c = coated_diffuse(alpha, Rgb(1), 1e-7f);
    c.max_depth = 24;
    const Vec3 wo = test::direction_at(theta);
    const Albedo expected = photon_walk_albedo(alpha, wo, 100000, 12), a = sampled_albedo(c, wo, 100000);
    const float se = std::hypot(expected.se.g, a.se.g);
    EXPECT_NEAR(a.mean.g, expected.mean.g, kSigmas * se) << alpha << " at " << theta;
    EXPECT_LT(se, 0.005f * expected.mean.g) << "too noisy to catch a 2% error";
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
        EXPECT_NEAR(sampled_albedo(d, wo, 2000).mean.g, 0.5f, 1e-4f) << theta;  // every walk weighs 0.5
        const Albedo a = sampled_albedo(m, wo), bare = sampled_albedo(metal, wo, 20000, 31);
        EXPECT_NEAR(a.mean.g, bare.mean.g, kSigmas * std::hypot(a.se.g, bare.se.g)) << theta;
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
