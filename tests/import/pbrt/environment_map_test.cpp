// pbrt-v4's equal-area octahedral environment maps, resampled to Radiant's lat-long maps.

#include "radiant/import/pbrt/environment_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "radiant/image/image_io.h"
#include "radiant/import/pbrt/importer.h"
#include "radiant/math/rng.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

// Uniform on the sphere: z uniform in [-1, 1], the azimuth uniform (Archimedes).
Vec3 random_direction(Rng& rng) {
  const Vec2 u = rng.next_vec2();
  const float z = 1 - 2 * u.x, r = std::sqrt(std::max(0.0f, 1 - z * z)), phi = 2 * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

TEST(EqualAreaMap, DirectionsRoundTrip) {
  Rng rng(1);
  for (int i = 0; i < 10000; ++i) {
    const Vec3 d = random_direction(rng);
    const Vec2 uv = equal_area_square_of(d);
    ASSERT_GE(uv.x, 0);
    ASSERT_LE(uv.x, 1);
    ASSERT_GE(uv.y, 0);
    ASSERT_LE(uv.y, 1);
    const Vec3 back = equal_area_direction_of(uv);
    ASSERT_NEAR(back.x, d.x, 1e-4f);
    ASSERT_NEAR(back.y, d.y, 1e-4f);
    ASSERT_NEAR(back.z, d.z, 1e-4f);
  }
  test::expect_near(equal_area_direction_of({0.5f, 0.5f}), {0, 0, 1});
  test::expect_near(equal_area_direction_of({0, 0}), {0, 0, -1});
}

// Equal area: uniform directions land uniformly on the square (chi-square over an 8 x 8 grid,
// 63 degrees of freedom: 99.9% of draws stay below 103).
TEST(EqualAreaMap, UniformDirectionsCoverTheSquareUniformly) {
  constexpr int kCells = 8, kSamples = 64000;
  std::vector<int> counts(kCells * kCells, 0);
  Rng rng(2);
  for (int i = 0; i < kSamples; ++i) {
    const Vec2 uv = equal_area_square_of(random_direction(rng));
    ++counts[std::size_t(std::min(kCells - 1, int(uv.y * kCells)) * kCells + std::min(kCells - 1, int(uv.x * kCells)))];
  }
  const double expected = double(kSamples) / (kCells * kCells);
  double chi2 = 0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 103);
}

// An infinite light's map, L = 1 + z in the light's frame, under "Rotate -90 1 0 0" (the map's
// +z becomes the world's +y): the imported environment is brightest straight up and follows
// 1 + y all round.
TEST(EqualAreaMap, PbrtInfiniteLightMapFollowsItsTransform) {
  test::TempDir dir;
  constexpr int n = 64;
  Film square(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      square.at(i, j) = Rgb(1 + equal_area_direction_of({(float(i) + 0.5f) / n, (float(j) + 0.5f) / n}).z);
  write_image(square, (std::filesystem::path(dir.path()) / "sky.exr").string(), {.exr_half = false});
  const PbrtImport p = import_pbrt(
      "Scale -1 1 1\nCamera \"perspective\"\nWorldBegin\nAttributeBegin\nRotate -90 1 0 0\n"
      "LightSource \"infinite\" \"string filename\" \"sky.exr\" \"float scale\" 2\nAttributeEnd\n"
      "Shape \"trianglemesh\" \"point3 P\" [1 0 0  0 1 0  0 0 1] \"integer indices\" [0 1 2]\n",
      "t.pbrt", dir.path());
  EXPECT_TRUE(p.report.empty()) << p.report.warnings()[0];
  ASSERT_EQ(p.scene.lights.size(), 1u);
  const auto& env = std::get<EnvironmentLight>(p.scene.lights[0]);
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const Vec3 d = random_direction(rng);
    EXPECT_NEAR(env.le(d).g, 2 * (1 + d.y), 0.12f) << d.x << " " << d.y << " " << d.z;
  }
}

// pbrt-v3's "mapname": a latitude-longitude map with +z up in the light's frame (u = phi / 2 pi
// from +x towards +y, v = theta / pi from +z). A map whose channels are 1 + z, 1 + x and 1 + y
// of the light's frame, under "Rotate -90 1 0 0" (light +z is world +y, light +y world -z), times
// L 1 and scale 2, gives 2 (1 + y), 2 (1 + x) and 2 (1 - z) in the world.
TEST(EqualAreaMap, PbrtV3LatLongMapFollowsItsTransform) {
  test::TempDir dir;
  constexpr int w = 128, h = 64;
  Film map(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const float theta = kPi * (float(j) + 0.5f) / h, phi = 2 * kPi * (float(i) + 0.5f) / w;
      const Vec3 d{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      map.at(i, j) = Rgb(1 + d.z, 1 + d.x, 1 + d.y);
    }
  write_image(map, (std::filesystem::path(dir.path()) / "sky.exr").string(), {.exr_half = false});
  const PbrtImport p = import_pbrt(
      "Scale -1 1 1\nCamera \"perspective\"\nWorldBegin\nAttributeBegin\nRotate -90 1 0 0\n"
      "LightSource \"infinite\" \"string mapname\" \"sky.exr\" \"rgb L\" [1 1 1] \"float scale\" 2\nAttributeEnd\n"
      "Shape \"trianglemesh\" \"point3 P\" [1 0 0  0 1 0  0 0 1] \"integer indices\" [0 1 2]\n",
      "t.pbrt", dir.path());
  EXPECT_TRUE(p.report.empty()) << p.report.warnings()[0];
  ASSERT_EQ(p.scene.lights.size(), 1u);
  const auto& env = std::get<EnvironmentLight>(p.scene.lights[0]);
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    const Vec3 d = random_direction(rng);
    const Rgb le = env.le(d);
    EXPECT_NEAR(le.r, 2 * (1 + d.y), 0.12f) << d.x << " " << d.y << " " << d.z;
    EXPECT_NEAR(le.g, 2 * (1 + d.x), 0.12f) << d.x << " " << d.y << " " << d.z;
    EXPECT_NEAR(le.b, 2 * (1 - d.z), 0.12f) << d.x << " " << d.y << " " << d.z;
  }
}

}  // namespace
}  // namespace radiant
