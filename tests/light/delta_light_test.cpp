// Point, spot and distant sources against PHYSICS.md: E = I cos / r^2, E = E_perp cos.

#include <gtest/gtest.h>

#include <cmath>

#include "light_test_helpers.h"

using namespace radiant;
using namespace radiant::test;

TEST(PointLight, IrradianceIsIntensityCosOverRSquared) {
  // I = 100, r = 2, theta = 60 degrees: E = 12.5.
  const PointLight bulb{{0, 0, 0}, Rgb(100), std::nullopt, false};
  const float theta = radians(60);
  const Vec3 receiver{0, 0, -2};
  const Vec3 normal{std::sin(theta), 0, std::cos(theta)};
  const LightSample s = bulb.sample_li(receiver, normal, {0.3f, 0.7f});
  ASSERT_TRUE(s.is_delta);
  EXPECT_FLOAT_EQ(s.pdf, 1);
  EXPECT_FLOAT_EQ(s.distance, 2);
  EXPECT_NEAR(s.value.r * dot(s.wi, normal), 12.5, 1e-5);
  // Doubling r quarters E.
  const LightSample far = bulb.sample_li({0, 0, -4}, normal, {0.5f, 0.5f});
  EXPECT_NEAR(far.value.r * dot(far.wi, normal), 12.5 / 4, 1e-5);
}

TEST(PointLight, PowerIsFourPiI) {
  const PointLight bulb{{1, 2, 3}, Rgb(100, 50, 1), std::nullopt, false};
  EXPECT_NEAR(bulb.power().r, 4 * M_PI * 100, 1e-3);
  EXPECT_NEAR(bulb.power().b, 4 * M_PI, 1e-5);
  // ... and equals the flux through a sphere around it: E(r) 4 pi r^2.
  const LightSample s = bulb.sample_li({1, 2, 8}, {0, 0, -1}, {});
  EXPECT_NEAR(s.value.r * 4 * M_PI * 25, bulb.power().r, 1e-2);
}

TEST(DistantLight, IrradianceIsEPerpCosWhereverTheReceiverIs) {
  const DistantLight sun{normalize(Vec3(1, -1, 0)), Rgb(3)};
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(100, -5, 7)}) {
    const LightSample s = sun.sample_li(p, {0, 1, 0}, {});
    EXPECT_TRUE(s.is_delta);
    EXPECT_TRUE(std::isinf(s.distance));
    EXPECT_NEAR(s.value.r * dot(s.wi, Vec3(0, 1, 0)), 3 * std::sqrt(0.5), 1e-6);
  }
}

TEST(DistantLight, IsTheLimitOfAFarPointSourceWithIOverR2EqualToEPerp) {
  const float R = 1e3f, e_perp = 2;
  const PointLight far{{0, R, 0}, Rgb(e_perp * R * R), std::nullopt, false};
  const DistantLight sun{{0, -1, 0}, Rgb(e_perp)};
  const Vec3 n = normalize(Vec3(0.3f, 1, 0));
  const float e_point = far.sample_li({0.5f, 0, 0}, n).value.r * dot(far.sample_li({0.5f, 0, 0}, n).wi, n);
  const float e_sun = sun.sample_li({}, n).value.r * dot(sun.sample_li({}, n).wi, n);
  EXPECT_NEAR(e_point, e_sun, 1e-3 * e_sun);
}

TEST(DistantLight, PowerIsEPerpTimesTheSceneCrossSection) {
  DistantLight sun{{0, -1, 0}, Rgb(2)};
  sun.bounds = {{0, 0, 0}, 3};
  EXPECT_NEAR(sun.power().r, 2 * M_PI * 9, 1e-4);
}

TEST(SpotLight, FullInsideTheInnerConeZeroOutsideTheOuterSmoothBetween) {
  SpotLight spot{{0, 0, 0}, {0, 0, -1}, Rgb(8), std::cos(radians(20)), std::cos(radians(30))};
  const Vec3 n{0, 0, 1};
  // On the axis at distance 2: I / r^2.
  EXPECT_NEAR(spot.sample_li({0, 0, -2}, n).value.r, 2, 1e-6);
  auto at_angle = [&](float deg) {
    const Vec3 w{std::sin(radians(deg)), 0, -std::cos(radians(deg))};
    return spot.sample_li(w * 2, n).value.r / 2;  // I(w) / I
  };
  EXPECT_NEAR(at_angle(19.9f), 1, 1e-6);
  EXPECT_EQ(at_angle(30.1f), 0);
  // Half-way in cos: the smoothstep is 1/2.
  const float half_cos = 0.5f * (std::cos(radians(20)) + std::cos(radians(30)));
  EXPECT_NEAR(at_angle(std::acos(half_cos) * 180 / kPi), 0.5, 1e-4);
  // Monotonic between.
  for (float a = 20; a < 30; a += 0.5f) EXPECT_GE(at_angle(a), at_angle(a + 0.5f));
}

TEST(SpotLight, PowerIsTheIntegralOfItsIntensity) {
  const SpotLight spot{{0, 0, 0}, {0, 1, 0}, Rgb(5), std::cos(radians(15)), std::cos(radians(40))};
  // Integrate I(w) over the sphere numerically in cos(theta).
  double flux = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double c = -1 + 2 * (i + 0.5) / n;
    const double s = std::sqrt(1 - c * c);
    flux += 5 * spot.falloff({float(s), float(c), 0}) * 2 * M_PI * (2.0 / n);
  }
  EXPECT_NEAR(spot.power().r, flux, 1e-3 * flux);
  // A cone with no smooth band is 2 pi I (1 - cos).
  const SpotLight hard{{0, 0, 0}, {0, 1, 0}, Rgb(1), 0.5f, 0.5f};
  EXPECT_NEAR(hard.power().r, 2 * M_PI * 0.5, 1e-5);
}
