// Properties every non-delta model must have, over many random directions and the parameter
// settings of model_cases.h: reciprocity, energy conservation (white furnace), and samples
// that agree with eval() and pdf().

#include <gtest/gtest.h>

#include <random>

#include "model_cases.h"
#include "radiant/math/rng.h"
#include "sphere_integration.h"

namespace radiant {
namespace {

using test::non_delta_cases;
using test::random_upper_direction;

float relative_difference(Rgb a, Rgb b) {
  float d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a[c] - b[c]) / std::max(1e-6f, std::abs(a[c]) + std::abs(b[c])));
  return d;
}

TEST(MaterialProperties, EveryModelIsReciprocal) {
  std::mt19937 rng(7);
  for (const auto& c : non_delta_cases()) {
    for (int i = 0; i < 2000; ++i) {
      const Vec3 wo = random_upper_direction(rng), wi = random_upper_direction(rng);
      const Rgb f = eval(c.bsdf, wo, wi), b = eval(c.bsdf, wi, wo);
      ASSERT_LT(relative_difference(f, b), 2e-4f) << c.name << " at wo = (" << wo.x << ", " << wo.y << ", " << wo.z
                                                  << "), wi = (" << wi.x << ", " << wi.y << ", " << wi.z << ")";
    }
  }
}

// Each sample's value is f |cos| / pdf and its pdf is pdf(wo, wi): the contract integrators
// rely on when they mix sampling strategies.
TEST(MaterialProperties, SampleValueIsEvalTimesCosOverPdf) {
  std::mt19937 dirs(11);
  Rng rng(5);
  for (const auto& c : non_delta_cases()) {
    int produced = 0;
    for (int i = 0; i < 4000; ++i) {
      const Vec3 wo = random_upper_direction(dirs);
      const BsdfSample s = sample(c.bsdf, wo, rng.next_float(), rng.next_vec2());
      if (!s.valid() || s.is_delta()) continue;
      ++produced;
      ASSERT_TRUE(s.value.is_finite()) << c.name;
      ASSERT_NEAR(std::abs(length(s.wi) - 1), 0, 1e-4f) << c.name;
      const float p = pdf(c.bsdf, wo, s.wi);
      ASSERT_NEAR(s.pdf, p, 1e-3f * p) << c.name;
      const Rgb expected = eval(c.bsdf, wo, s.wi) * (std::abs(s.wi.z) / p);
      ASSERT_LT(relative_difference(s.value, expected), 1e-3f) << c.name;
      ASSERT_EQ(s.flags & flags(c.bsdf), s.flags & ~kBsdfSpecular) << c.name << ": a flag the model does not declare";
    }
    EXPECT_GT(produced, 1000) << c.name;
  }
}

// White furnace (pbrt's test): the directional albedo, estimated from 16k importance samples,
// never exceeds 1 (+1% slack), and the model's own albedo() agrees with that estimate.
TEST(MaterialProperties, WhiteFurnaceAlbedoAtMostOne) {
  std::mt19937 dirs(3);
  for (const auto& c : non_delta_cases()) {
    for (int k = 0; k < 12; ++k) {
      const Vec3 wo = k == 0 ? Vec3(0, 0, 1) : random_upper_direction(dirs);
      Rng rng(100 + static_cast<std::uint64_t>(k));
      Rgb sum(0);
      constexpr int n = 16384;
      for (int i = 0; i < n; ++i) {
        const BsdfSample s = sample(c.bsdf, wo, rng.next_float(), rng.next_vec2());
        if (s.valid()) sum += s.value;
      }
      const Rgb estimate = sum / float(n);
      const Rgb own = albedo(c.bsdf, wo);
      for (int ch = 0; ch < 3; ++ch) {
        if (c.energy_bounded) {
          EXPECT_LE(estimate[ch], 1.01f) << c.name << " at cos theta_o = " << wo.z;
          EXPECT_LE(own[ch], 1.01f) << c.name << " at cos theta_o = " << wo.z;
        }
        EXPECT_NEAR(own[ch], estimate[ch], 0.01f + 0.03f * estimate[ch]) << c.name << " at cos theta_o = " << wo.z;
      }
    }
  }
}

// Where a model says f = 0 (below the horizon, either side) it must say so consistently.
TEST(MaterialProperties, NothingIsReflectedThroughAnOpaqueSurface) {
  std::mt19937 rng(13);
  for (const auto& c : non_delta_cases()) {
    for (int i = 0; i < 200; ++i) {
      const Vec3 wo = random_upper_direction(rng), wi = random_upper_direction(rng);
      const Vec3 below{wi.x, wi.y, -wi.z};
      EXPECT_TRUE(eval(c.bsdf, wo, below).is_black()) << c.name;
      EXPECT_EQ(pdf(c.bsdf, wo, below), 0) << c.name;
      EXPECT_FALSE(sample(c.bsdf, {wo.x, wo.y, -wo.z}, 0.5f, {0.3f, 0.6f}).valid()) << c.name;
    }
  }
}

// A near-mirror Phong lobe (exponent 1e9) gives finite values: a sampled mirror direction a
// hair past cos = 1 must not overflow cos^n.
TEST(MaterialProperties, PhongStaysFiniteAtHugeExponents) {
  Rng rng(11);
  for (const float n : {1e6f, 1e9f, 1e20f}) {
    const Phong phong{Rgb(0.3f), Rgb(0.6f), n};
    for (int i = 0; i < 2000; ++i) {
      const Vec3 wo = normalize(Vec3{rng.next_float() - 0.5f, rng.next_float() - 0.5f, 0.05f + rng.next_float()});
      const BsdfSample s = phong.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()});
      if (s.pdf > 0) {
        ASSERT_TRUE(s.value.is_finite()) << n;
        ASSERT_TRUE(std::isfinite(s.pdf)) << n;
        ASSERT_LE(s.value.max_component(), 1.0f + 1e-3f) << n;
      }
      ASSERT_TRUE(phong.eval(wo, mirror_about_normal(wo)).is_finite()) << n;
    }
  }
}

}  // namespace
}  // namespace radiant
