// Sky and environment lights: PHYSICS.md's uniform sky (E = pi L, pi L (1 + cos b) / 2 tilted),
// the CIE overcast sky, lat-long maps, and their sampling against pdf_li.

#include <gtest/gtest.h>

#include <cmath>

#include "light_test_helpers.h"

using namespace radiant;
using namespace radiant::test;

namespace {

constexpr Vec3 kUp{0, 1, 0};

Vec3 tilted(float degrees) { return {std::sin(radians(degrees)), std::cos(radians(degrees)), 0}; }

// A lat-long map whose upper half is `sky` and lower half black: a uniform sky as an image.
Film half_white_map(int w, int h, float sky) {
  Film f(w, h);
  for (int y = 0; y < h / 2; ++y)
    for (int x = 0; x < w; ++x) f.at(x, y) = Rgb(sky);
  return f;
}

// An uneven map: a bright blob, a gradient and black pixels, for the chi-square test.
Film uneven_map(int w, int h) {
  Film f(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float g = 0.1f + float(x) / float(w) * float(h - y) / float(h);
      const bool blob = std::abs(x - w / 3) < 2 && std::abs(y - h / 4) < 2;
      f.at(x, y) = (x + y) % 7 == 0 ? Rgb(0) : Rgb(blob ? 10 : g);
    }
  return f;
}

}  // namespace

TEST(SkyLight, UniformSkyGivesPiLOnAHorizontalSurface) {
  const SkyLight sky{Rgb(1.5f), SkyModel::kUniform, kUp, {}};
  // Cosine sampling about the normal makes this exact with any number of samples.
  EXPECT_NEAR(estimate_irradiance(sky, {}, kUp, 1), M_PI * 1.5, 1e-5);
  EXPECT_NEAR(estimate_irradiance(sky, {}, kUp, 1000), M_PI * 1.5, 1e-5);
}

TEST(SkyLight, TiltedSurfaceSeesPiL1PlusCosBetaOverTwo) {
  const SkyLight sky{Rgb(1), SkyModel::kUniform, kUp, {}};
  // Tolerance 3 sigma: the estimator is pi L or 0, as the direction is above the horizon or not.
  EXPECT_NEAR(estimate_irradiance(sky, {}, tilted(60), 1 << 18), 2.356194, 8e-3);
  EXPECT_NEAR(estimate_irradiance(sky, {}, tilted(90), 1 << 18), 1.570796, 1e-2);
  // The error shrinks with samples.
  double previous = 1e9;
  for (int n : {64, 1024, 16384, 65536}) {
    const double err = rms_error(sky, {}, tilted(60), n, 2.356194);
    EXPECT_LT(err, previous) << n;
    previous = err;
  }
}

TEST(SkyLight, OvercastSkyIsThreeTimesBrighterAtTheZenithThanAtTheHorizon) {
  const SkyLight sky{Rgb(3), SkyModel::kOvercast, kUp, {}};
  EXPECT_NEAR(sky.le(kUp).r, 3, 1e-6);
  EXPECT_NEAR(sky.le(normalize(Vec3(1, 1e-6f, 0))).r, 1, 1e-5);
  EXPECT_EQ(sky.le(-kUp).r, 0);
  // Horizontal E = 2 pi L_z integral of (1 + 2 mu) mu / 3 d mu = 7 pi L_z / 9.
  EXPECT_NEAR(estimate_irradiance(sky, {}, kUp, 1 << 18), 7 * M_PI * 3 / 9, 5e-3);
}

TEST(SkyLight, PowerIsTheCrossSectionTimesTheRadianceOverTheSky) {
  SkyLight sky{Rgb(2), SkyModel::kUniform, kUp, {{0, 0, 0}, 3}};
  EXPECT_NEAR(sky.power().r, M_PI * 9 * 2 * M_PI * 2, 1e-3);
  sky.model = SkyModel::kOvercast;
  EXPECT_NEAR(sky.power().r, M_PI * 9 * 4 * M_PI / 3 * 2, 1e-3);
}

TEST(SkyLight, DistantSourcesOfTheSkyGiveItsIrradiance) {
  const SkyLight sky{Rgb(1), SkyModel::kUniform, kUp, {}};
  DeltaLights lights;
  lights.distants = sky.as_distant_lights(64);
  EXPECT_NEAR(irradiance_from(lights, {}, kUp), M_PI, 1e-4);  // exact for the midpoint rings
  EXPECT_NEAR(irradiance_from(lights, {}, tilted(60)), 2.356194, 0.05);
}

TEST(SkyLight, SampledDirectionsFollowPdfLi) {
  const SkyLight sky{Rgb(1), SkyModel::kOvercast, kUp, {}};
  for (float beta : {0.0f, 60.0f}) {
    const Vec3 n = tilted(beta);
    DirectionChiSquare test{n, kPi / 2};
    const double p = test.p_value([&](Vec2 u) -> std::optional<Vec3> {
      const LightSample s = sky.sample_li({}, n, u);
      return s.valid() ? std::optional<Vec3>(s.wi) : std::nullopt;
    }, [&](Vec3 w) { return double(sky.pdf_li({}, n, w)); }, 100000);
    EXPECT_GT(p, 0.01) << beta;
  }
}

TEST(EnvironmentLight, MapCoordinatesRoundTrip) {
  const EnvironmentLight env = EnvironmentLight::from_image(half_white_map(8, 4, 1), radians(30));
  for (Vec2 uv : {Vec2(0.1f, 0.2f), Vec2(0.75f, 0.9f), Vec2(0.5f, 0.5f)}) {
    const Vec2 back = env.uv_of(env.direction_of(uv));
    EXPECT_NEAR(back.x, uv.x, 1e-5);
    EXPECT_NEAR(back.y, uv.y, 1e-5);
  }
  const EnvironmentLight plain = EnvironmentLight::from_image(half_white_map(8, 4, 1));
  EXPECT_NEAR(plain.direction_of({0.5f, 0.5f}).z, -1, 1e-6);  // the centre looks along -z
  EXPECT_NEAR(plain.direction_of({0.5f, 0.0f}).y, 1, 1e-6);   // the top row is the zenith
}

TEST(EnvironmentLight, HalfWhiteMapIsAUniformSky) {
  const EnvironmentLight env = EnvironmentLight::from_image(half_white_map(64, 32, 1));
  EXPECT_NEAR(estimate_irradiance(env, {}, kUp, 1 << 18), M_PI, 1e-2);
  EXPECT_NEAR(estimate_irradiance(env, {}, tilted(60), 1 << 18), 2.356194, 1e-2);
  EXPECT_NEAR(estimate_irradiance(env, {}, tilted(90), 1 << 18), 1.570796, 1e-2);
  double previous = 1e9;
  for (int n : {64, 1024, 16384, 65536}) {
    const double err = rms_error(env, {}, tilted(60), n, 2.356194);
    EXPECT_LT(err, previous) << n;
    previous = err;
  }
}

TEST(EnvironmentLight, PowerIsTheCrossSectionTimesTheRadianceOverTheSphere) {
  EnvironmentLight env = EnvironmentLight::from_image(half_white_map(64, 32, 2));
  env.bounds = {{0, 0, 0}, 2};
  EXPECT_NEAR(env.power().r, M_PI * 4 * 2 * M_PI * 2, 1e-2);
}

TEST(EnvironmentLight, SampledDirectionsFollowPdfLi) {
  const EnvironmentLight env = EnvironmentLight::from_image(uneven_map(32, 16), radians(20));
  // Pixel edges cut the bins in phi too: a fine quadrature both ways.
  DirectionChiSquare test{kUp, kPi, 16, 32, 128, 128};
  const double p = test.p_value([&](Vec2 u) -> std::optional<Vec3> {
    const LightSample s = env.sample_li({}, {}, u);
    if (s.valid()) {
      EXPECT_NEAR(s.pdf, env.pdf_li({}, {}, s.wi), 1e-3 * s.pdf);
    }
    return s.valid() ? std::optional<Vec3>(s.wi) : std::nullopt;
  }, [&](Vec3 w) { return double(env.pdf_li({}, {}, w)); }, 200000);
  EXPECT_GT(p, 0.01);
  // Radiance follows the map: the bright blob is found where it was painted.
  EXPECT_EQ(env.le(env.direction_of({11.5f / 32, 4.5f / 16})).r, 10);  // pixel (11, 4)
}

TEST(Lights, ContributionsAreAdditive) {
  // E from a point, a line, a quad's point split and a sky together is the sum of each alone;
  // two lights of half the strength equal one.
  const PointLight bulb{{0.5f, 2, 0}, Rgb(4), std::nullopt, false};
  const PointLight half_bulb{{0.5f, 2, 0}, Rgb(2), std::nullopt, false};
  const LineLight line{{-1, 1, 0}, {1, 1, 0}, Rgb(1)};
  const SkyLight sky{Rgb(0.5f), SkyModel::kUniform, kUp, {}};
  const std::vector<Light> all{bulb, line, sky};
  const Vec3 n = tilted(20);
  double separate = 0;
  for (const Light& l : all) separate += irradiance_from(delta_lights_of({l}, 16), {}, n);
  EXPECT_NEAR(irradiance_from(delta_lights_of(all, 16), {}, n), separate, 1e-5 * separate);
  EXPECT_NEAR(irradiance_from(delta_lights_of({half_bulb, half_bulb}), {}, n),
              irradiance_from(delta_lights_of({bulb}), {}, n), 1e-6);
  // The same with sampled estimates: the sum of the estimators of each light.
  const LineLight half_line{{-1, 1, 0}, {1, 1, 0}, Rgb(0.5f)};
  EXPECT_NEAR(estimate_irradiance(half_line, {}, n, 4096) * 2, estimate_irradiance(line, {}, n, 4096), 1e-5);
}
