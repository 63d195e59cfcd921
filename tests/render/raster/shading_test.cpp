// Shading against closed forms (PHYSICS.md): Lambert under distant and point lights,
// additivity, flat vs Gouraud vs Phong.

#include "radiant/render/raster/raster_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/import/builtin_scenes.h"
#include "radiant/import/common/emitters.h"
#include "radiant/math/rng.h"
#include "radiant/render/raster/point_light_batch.h"
#include "radiant/render/raster/shade.h"
#include "radiant/render/raster/shadow_maps.h"
#include "raster_test_scenes.h"

using namespace radiant;
using namespace radiant::test;

namespace {

constexpr ShadingMode kAllModes[] = {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong};

raster::RasterOptions options(int w, int h, ShadingMode mode) {
  raster::RasterOptions o;
  o.width = w;
  o.height = h;
  o.shading = mode;
  return o;
}

// A 2 x 2 quad in the xy plane facing +z.
TriangleMesh floor_quad(float half = 1) {
  return make_quad({-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0});
}

}  // namespace

TEST(Shading, LambertUnderADistantLightIsRhoECosOverPiEverywhere) {
  const Rgb rho(0.5f, 0.25f, 0.8f);
  const float theta = radians(60);
  DistantLight sun;
  sun.direction = normalize(Vec3(std::sin(theta), 0, -std::cos(theta)));
  sun.irradiance = Rgb(3);
  const Scene scene = single_mesh_scene(floor_quad(), lambert("m", rho), {sun}, camera_looking_down_z(1, 60));
  for (ShadingMode mode : kAllModes) {
    const Film film = raster::render(scene, options(32, 32, mode));
    const Rgb expect = rho * (3 * std::cos(theta) / kPi);
    for (const Rgb& p : film.pixels()) {  // the quad fills the view
      ASSERT_NEAR(p.r, expect.r, 1e-5f * expect.r);
      ASSERT_NEAR(p.g, expect.g, 1e-5f * expect.g);
      ASSERT_NEAR(p.b, expect.b, 1e-5f * expect.b);
    }
  }
}

TEST(Shading, PointLightFallsOffAsInverseSquareTimesCosine) {
  // Light at height h over the origin; PHYSICS.md: E = I cos / r^2. The pixel seeing the foot
  // (r = h) and the one seeing the point at r = 2h (cos = 1/2) differ by a factor of 8.
  const float h = 1, I = 100, rho = 0.5f;
  const PointLight bulb{{0, 0, h}, Rgb(I), std::nullopt, false};
  const int size = 201;  // odd: pixel 100 looks straight at the origin
  Camera cam = camera_looking_down_z(2, 90);  // sees x, y in [-2, 2]
  const Scene scene = single_mesh_scene(floor_quad(3), lambert("m", Rgb(rho)), {bulb}, cam);
  const Film film = raster::render(scene, options(size, size, ShadingMode::kPhong));

  auto expected_at = [&](int px, int py) {
    const Vec3 d = cam.ray_direction(float(px) + 0.5f, float(py) + 0.5f, size, size);
    const Vec3 p = cam.position + d * (-cam.position.z / d.z);
    const Vec3 to_light = bulb.position - p;
    const float r2 = length_squared(to_light);
    return rho / kPi * I * (to_light.z / std::sqrt(r2)) / r2;
  };
  for (int py = 0; py < size; py += 7)
    for (int px = 0; px < size; px += 7)
      ASSERT_NEAR(film.at(px, py).r, expected_at(px, py), 2e-5f * expected_at(px, py)) << px << "," << py;

  const float foot = film.at(100, 100).r;
  EXPECT_NEAR(foot, rho / kPi * I / (h * h), 1e-4f * foot);  // 15.9155
  // r = 2h at horizontal distance sqrt(3) h = 86.6 pixels at 50 pixels per unit.
  const int px = 100 + int(std::lround(std::sqrt(3.0f) * 50));
  const float at_2r = film.at(px, 100).r;
  EXPECT_NEAR(foot / at_2r, 8, 0.05);
}

TEST(Shading, LightsAreAdditive) {
  const Vec3 where{0.3f, -0.2f, 1.5f};
  const PointLight one{where, Rgb(10), std::nullopt, false};
  const PointLight half{where, Rgb(5), std::nullopt, false};
  const Material m{"shiny", Phong{Rgb(0.4f), Rgb(0.4f), 40}, true};
  const Camera cam = camera_looking_down_z(2, 70);
  const Film a = raster::render(single_mesh_scene(make_uv_sphere({}, 0.8f, 32, 16), m, {one}, cam), options(48, 48, ShadingMode::kPhong));
  const Film b = raster::render(single_mesh_scene(make_uv_sphere({}, 0.8f, 32, 16), m, {half, half}, cam), options(48, 48, ShadingMode::kPhong));
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels().size(); ++i) {
    ASSERT_NEAR(a.pixels()[i].g, b.pixels()[i].g, 1e-5f * (1 + a.pixels()[i].g));
    sum += a.pixels()[i].g;
  }
  EXPECT_GT(sum, 1);  // the sphere is lit at all
}

TEST(Shading, GouraudLosesTheHighlightThatPhongCatches) {
  // PHYSICS.md: square corners (+-1, +-1, 0), normal +z, point light and eye at (0, 0, 1),
  // Blinn exponent 100. At the corners n.h = 0.57735 and the specular term is ~1e-24.
  const float I = 1, kd = 0.5f, ks = 0.5f, n = 100;
  const PointLight bulb{{0, 0, 1}, Rgb(I), std::nullopt, false};
  const Material m{"blinn", Blinn{Rgb(kd), Rgb(ks), n}, true};
  const Scene scene = single_mesh_scene(floor_quad(1), m, {bulb}, camera_looking_down_z(1, 100));
  const int size = 101;
  const Film gouraud = raster::render(scene, options(size, size, ShadingMode::kGouraud));
  const Film phong = raster::render(scene, options(size, size, ShadingMode::kPhong));

  const float diffuse_corner = kd / kPi * I * 0.19245f;  // cos / r^2 = (1/sqrt 3) / 3
  const float phong_centre = kd / kPi * I + ks * Blinn::normalization(n) * I;
  EXPECT_NEAR(gouraud.at(50, 50).r, diffuse_corner, 1e-4f);
  EXPECT_NEAR(phong.at(50, 50).r, phong_centre, 1e-4f * phong_centre);
  EXPECT_GT(phong.at(50, 50).r / gouraud.at(50, 50).r, 50);
}

TEST(Shading, FlatGivesOneValuePerTriangle) {
  // A quad split on its diagonal under a nearby point light: per-pixel shading varies inside
  // each triangle, flat shading does not.
  const PointLight bulb{{0.4f, 0.3f, 0.5f}, Rgb(2), std::nullopt, false};
  const Scene scene = single_mesh_scene(floor_quad(1), lambert("m", Rgb(0.7f)), {bulb}, camera_looking_down_z(1, 90));
  const int size = 64;
  const Film flat = raster::render(scene, options(size, size, ShadingMode::kFlat));
  const Film phong = raster::render(scene, options(size, size, ShadingMode::kPhong));
  // The split runs from (-1,-1) to (1,1): on screen from bottom-left to top-right.
  float lo[2] = {1e9f, 1e9f}, hi[2] = {-1e9f, -1e9f}, phong_lo = 1e9f, phong_hi = -1e9f;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const int side_sign = (x + y) - (size - 1);
      if (std::abs(side_sign) < 2) continue;  // skip pixels on the diagonal
      const int side = side_sign < 0 ? 0 : 1;
      lo[side] = std::min(lo[side], flat.at(x, y).r);
      hi[side] = std::max(hi[side], flat.at(x, y).r);
      phong_lo = std::min(phong_lo, phong.at(x, y).r);
      phong_hi = std::max(phong_hi, phong.at(x, y).r);
    }
  EXPECT_EQ(lo[0], hi[0]);
  EXPECT_EQ(lo[1], hi[1]);
  EXPECT_NE(lo[0], lo[1]);
  EXPECT_GT(phong_hi, 2 * phong_lo);
}

TEST(Shading, EmittersShowTheirRadianceToTheFrontOnly) {
  Scene scene = single_mesh_scene(floor_quad(1), lambert("m", Rgb(0.5f)), {}, camera_looking_down_z(1, 60));
  attach_area_light(scene.meshes[0], 0, {.radiance = Rgb(4, 2, 1)}, scene.lights);
  const Film front = raster::render(scene, options(16, 16, ShadingMode::kPhong));
  EXPECT_FLOAT_EQ(front.at(8, 8).r, 4);
  EXPECT_FLOAT_EQ(front.at(8, 8).b, 1);
  scene.camera.position = {0, 0, -1};  // from behind: one-sided emitter, lit by nothing
  const Film back = raster::render(scene, options(16, 16, ShadingMode::kPhong));
  EXPECT_FLOAT_EQ(back.at(8, 8).r, 0);
}

TEST(Shading, OutputIsTheSameForAnyThreadCount) {
  const PointLight bulb{{1, 1, 2}, Rgb(5), std::nullopt, false};
  const Material m{"shiny", Phong{Rgb(0.5f), Rgb(0.3f), 20}, true};
  const Scene scene = single_mesh_scene(make_uv_sphere({}, 1, 40, 20), m, {bulb}, camera_looking_down_z(3, 60));
  raster::RasterOptions o = options(200, 150, ShadingMode::kPhong);
  o.threads = 1;
  const Film a = raster::render(scene, o);
  o.threads = 2;
  const Film b = raster::render(scene, o);
  ASSERT_EQ(a.pixels().size(), b.pixels().size());
  for (std::size_t i = 0; i < a.pixels().size(); ++i) ASSERT_EQ(a.pixels()[i], b.pixels()[i]);
}

// The Lambertian fast path (point_light_batch.h) against the general light loop, at points all
// over the Cornell box lit by its light's 16 cosine point samples, with and without shadows,
// and under isotropic and two-sided sources: the same radiance to float rounding, from the
// SSE2 loop and (where the processor has it) the AVX2 one.
TEST(Shading, TheLambertianPointLightBatchIsTheGeneralLoop) {
  const Scene cornell = *builtin_scene("cornell");
  DeltaLights lights = delta_lights_of(cornell.lights, 16);
  PointLight lamp;  // an isotropic one and a two-sided cosine one besides
  lamp.position = {100, 400, 300};
  lamp.intensity = Rgb(5000, 4000, 3000);
  lights.points.push_back(lamp);
  lamp.position = {400, 300, 100};
  lamp.cosine_axis = normalize(Vec3(0.3f, -1, 0.2f));
  lamp.two_sided = true;
  lights.points.push_back(lamp);
  const raster::PointLightBatch batch = raster::PointLightBatch::of(lights);
  ASSERT_TRUE(batch.usable());
  ASSERT_EQ(batch.count, 18u);
  const raster::ShadowMaps maps(cornell, lights, 128);
  const Bsdf bsdf = Lambert{Rgb(0.7f, 0.5f, 0.3f)};
  Rng rng(4, 1);
  int compared = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3 p{556 * rng.next_float(), 548 * rng.next_float(), 559 * rng.next_float()};
    const Vec3 n = normalize(Vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f));
    const Vec3 to_eye = normalize(Vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f));
    const raster::SurfacePoint sp{p, n, n};
    for (const raster::ShadowMaps* shadows : {static_cast<const raster::ShadowMaps*>(nullptr), &maps}) {
      const Rgb general = raster::shade(bsdf, true, sp, to_eye, lights, Rgb(0.01f), shadows);
      const Rgb fast = raster::shade(bsdf, true, sp, to_eye, lights, Rgb(0.01f), shadows, &batch);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(fast[c], general[c], 1e-5f * std::max(general[c], 1e-3f)) << k;
      compared += general.g > 0.02f;
      // Each width directly (the ambient term and the viewer's side are shade()'s).
      if (!(dot(to_eye, n) > 0)) continue;
      const Rgb direct = general - Rgb(0.01f) * Rgb(0.7f, 0.5f, 0.3f);
      const Rgb sse = raster::detail::lambert_point_lights_sse(Rgb(0.7f, 0.5f, 0.3f), p, n, n, batch, shadows);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(sse[c], direct[c], 1e-5f * std::max(general[c], 1e-3f)) << k;
      if (!raster::detail::has_avx2()) continue;
      const Rgb avx2 = raster::detail::lambert_point_lights_avx2(Rgb(0.7f, 0.5f, 0.3f), p, n, n, batch, shadows);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(avx2[c], direct[c], 1e-5f * std::max(general[c], 1e-3f)) << k;
    }
  }
  EXPECT_GT(compared, 1000) << "points lit beyond the ambient term";
  // Not all point sources: no batch.
  lights.distants.push_back(DistantLight{});
  EXPECT_FALSE(raster::PointLightBatch::of(lights).usable());
}
