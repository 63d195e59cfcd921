// Rasterizer shadows from depth maps: where the geometry says the shadow is, and agreement
// with the ray tracer's exact hard shadows.

#include "radiant/render/raster/shadow_maps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "radiant/import/builtin_scenes.h"
#include "radiant/math/rng.h"
#include "radiant/render/raster/raster_context.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/trace/trace_renderer.h"
#include "raster_test_scenes.h"

using namespace radiant;

namespace {

// A 8 x 8 floor at y = 0 and a 1 x 1 plate at height 1 above the origin.
Scene floor_and_plate(std::vector<Light> lights) {
  Scene s;
  s.source = "test";
  s.materials.push_back(test::lambert("white", Rgb(0.5f)));
  TriangleMesh floor = make_quad(Vec3(0, 0, 0), {8, 8}, {0, 1, 0});
  TriangleMesh plate = make_quad(Vec3(0, 1, 0), {1, 1}, {0, 1, 0});
  assign_material(floor, 0);
  assign_material(plate, 0);
  s.meshes.push_back(std::move(floor));
  s.meshes.push_back(std::move(plate));
  s.lights = std::move(lights);
  s.camera.position = {0, 6, 6};
  s.camera.look_at = {0, 0, 0};
  return s;
}

constexpr Vec3 kUp{0, 1, 0};

}  // namespace

TEST(ShadowMaps, APointLightsShadowHasTheSizeOfSimilarTriangles) {
  // Light at height 2 over a plate of half-width 0.5 at height 1: the shadow's half-width on
  // the floor is 0.5 * 2 / (2 - 1) = 1.
  const Scene scene = floor_and_plate({PointLight{{0, 2, 0}, Rgb(1), std::nullopt}});
  const DeltaLights lights = delta_lights_of(scene.lights);
  const raster::ShadowMaps maps(scene, lights, 1024);
  EXPECT_EQ(maps.visibility(0, {0, 0, 0}, kUp), 0.0f);
  EXPECT_EQ(maps.visibility(0, {0.9f, 0, 0.3f}, kUp), 0.0f);
  EXPECT_EQ(maps.visibility(0, {1.1f, 0, 0.3f}, kUp), 1.0f);
  EXPECT_EQ(maps.visibility(0, {0.3f, 0, -1.1f}, kUp), 1.0f);
  EXPECT_EQ(maps.visibility(0, {-2.5f, 0, 2.5f}, kUp), 1.0f);
  // The plate's own top is lit (no acne), and so is a point beside the light.
  EXPECT_EQ(maps.visibility(0, {0.2f, 1, 0.1f}, kUp), 1.0f);
  EXPECT_EQ(maps.visibility(0, {3, 2, 0}, kUp), 1.0f);
}

// The maps keep 16-bit depth codes, whose step is a fixed fraction of depth (5e-4 here):
// every point of the floor, out to grazing light, and of the plate's top must be lit (no acne
// from the coarser depths), and the shadow keep its place. A light at height h over the plate
// at height 1 casts a shadow of half-width 0.5 h / (h - 1): 1 for h = 2, 0.51 for h = 50 (whose
// texels are 0.1 wide on the floor).
TEST(ShadowMaps, DepthCodesKeepTheShadowAndAddNoAcne) {
  for (const float h : {2.0f, 50.0f}) {
    const Scene scene = floor_and_plate({PointLight{{0, h, 0}, Rgb(1), std::nullopt}});
    const raster::ShadowMaps maps(scene, delta_lights_of(scene.lights), 1024);
    const float edge = 0.5f * h / (h - 1), blur = h > 10 ? 0.12f : 0.05f;
    int under = 0, beside = 0;
    for (float x = -3.93f; x < 4; x += 0.11f)
      for (float z = -3.91f; z < 4; z += 0.13f) {
        const float d = std::max(std::abs(x), std::abs(z));
        if (d < edge - blur) {
          EXPECT_EQ(maps.visibility(0, {x, 0, z}, kUp), 0.0f) << h << ": " << x << ", " << z;
          ++under;
        }
        if (d > edge + blur) {
          EXPECT_EQ(maps.visibility(0, {x, 0, z}, kUp), 1.0f) << h << ": " << x << ", " << z;
          ++beside;
        }
        if (d < 0.5f) {
          EXPECT_EQ(maps.visibility(0, {x, 1, z}, kUp), 1.0f) << h << ": plate " << x << ", " << z;
        }
      }
    EXPECT_GT(under, 20);
    EXPECT_GT(beside, 2000);
  }
}

// A source far outside the scene (about 18 radii): its codes must span the depths the scene
// can occupy, not the octaves from the near plane. A plate 0.31 over a floor, a lone light
// (1024 texels: the 1.5-texel offset lifts the floor's receivers 0.292 towards the plate),
// leaves a margin of 0.018, which codes spanning 17.5 octaves (steps of 0.05 there) let light
// through; spanning the scene's one octave, their steps are 0.0015.
TEST(ShadowMaps, AFarSourcesCodesSpanTheSceneNotItsNearPlane) {
  Scene s = floor_and_plate({PointLight{{30, 90, 30}, Rgb(1), std::nullopt}});
  s.meshes[1] = make_quad(Vec3(-1.2f, 0.31f, 0.5f), {0.8f, 0.8f}, {0, 1, 0});
  assign_material(s.meshes[1], 0);
  const raster::ShadowMaps maps(s, delta_lights_of(s.lights), 512);
  // The lifted receivers see the plate 0.018 above them: their shadow is the plate moved by
  // 0.018 (30, 30) / 89.7 = 0.006 away from the light. Inside it by 0.2, past the filter's
  // reach: dark; 1.5 further along x, clear of plate and shadow: lit.
  const Vec3 centre{-1.2f - 0.006f, 0, 0.5f - 0.006f};
  int dark = 0, lit = 0;
  for (float dx = -0.2f; dx <= 0.201f; dx += 0.05f)
    for (float dz = -0.2f; dz <= 0.201f; dz += 0.05f) {
      dark += maps.visibility(0, centre + Vec3(dx, 0, dz), kUp) == 0;
      lit += maps.visibility(0, centre + Vec3(dx + 1.5f, 0, dz), kUp) == 1;
    }
  EXPECT_EQ(dark, 81);
  EXPECT_EQ(lit, 81);
}

TEST(ShadowMaps, ADistantLightsShadowIsThePlateShiftedAlongTheLight) {
  // Light travelling down and along +x at 45 degrees: the shadow is the plate moved by 1 in x.
  const Vec3 direction = normalize(Vec3(1, -1, 0));
  const Scene scene = floor_and_plate({DistantLight{direction, Rgb(1)}});
  const raster::ShadowMaps maps(scene, delta_lights_of(scene.lights), 1024);
  EXPECT_EQ(maps.visibility(0, {1, 0, 0}, kUp), 0.0f);
  EXPECT_EQ(maps.visibility(0, {1.4f, 0, 0.4f}, kUp), 0.0f);
  EXPECT_EQ(maps.visibility(0, {0, 0, 0}, kUp), 1.0f);  // under the plate, but lit from the side
  EXPECT_EQ(maps.visibility(0, {1.6f, 0, 0}, kUp), 1.0f);
  EXPECT_EQ(maps.visibility(0, {1, 0, 0.6f}, kUp), 1.0f);
  EXPECT_EQ(maps.visibility(0, {0, 1, 0}, kUp), 1.0f);  // the plate's top
}

TEST(ShadowMaps, TheShadowedRasterImageMatchesTheRayTracersHardShadows) {
  // One light at a time (the direct tracer picks one light per sample); its delta lights make
  // it deterministic, with exact hard shadows.
  for (const Light& light : {Light(PointLight{{0.3f, 2.5f, 0.2f}, Rgb(4), std::nullopt}),
                             Light(DistantLight{normalize(Vec3(1, -2, 0.5f)), Rgb(1)})}) {
    const Scene scene = floor_and_plate({light});
    const int size = 96;
    raster::RasterOptions r;
    r.width = r.height = size;
    r.shadows = true;
    r.shadow_map_resolution = 2048;
    const Film raster = raster::render(scene, r);
    r.shadows = false;
    const Film unshadowed = raster::render(scene, r);
    trace::TraceOptions t;
    t.width = t.height = size;
    t.spp = 1;
    t.filter = trace::FilterKind::kPoint;  // pixel centres, as the rasterizer shades
    t.integrator.kind = trace::IntegratorKind::kDirect;
    t.progress = false;
    const Film traced = trace::render(scene, t);
    // Pixels that differ: only along the shadow's edges (a texel of filtering either way).
    int differ = 0, shadowed = 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const float a = raster.at(x, y).g, b = traced.at(x, y).g;
        if (std::abs(a - b) > 1e-3f * std::max(b, 1e-3f) + 1e-5f) ++differ;
        if (b < 0.999f * unshadowed.at(x, y).g) ++shadowed;
      }
    EXPECT_GT(shadowed, size * size / 100) << "the scene must have shadows to compare";
    EXPECT_LT(differ, size / 4) << differ << " pixels differ, " << shadowed << " shadowed";
    std::printf("%d shadowed pixels, %d differ\n", shadowed, differ);
  }
}

// A context keeps its maps while nothing they depend on changes, and draws them again when a
// light moves: each frame must be what a fresh render of the scene as it is gives.
TEST(ShadowMaps, AContextKeepsItsMapsUntilALightMoves) {
  Scene scene = floor_and_plate({PointLight{{0, 2, 0}, Rgb(4), std::nullopt}});
  raster::RasterOptions r;
  r.width = r.height = 48;
  r.shadows = true;
  r.shadow_map_resolution = 256;
  raster::RasterContext context;
  const Film first = context.render(scene, r);
  const Film again = context.render(scene, r);  // the kept maps
  std::get<PointLight>(scene.lights[0]).position = {1.5f, 2, 0.5f};
  const Film moved = context.render(scene, r);
  const Film fresh_moved = raster::render(scene, r);
  std::size_t same_again = 0, same_moved = 0, changed = 0;
  for (std::size_t i = 0; i < first.pixels().size(); ++i) {
    same_again += again.pixels()[i] == first.pixels()[i];
    same_moved += moved.pixels()[i] == fresh_moved.pixels()[i];
    changed += !(moved.pixels()[i] == first.pixels()[i]);
  }
  EXPECT_EQ(same_again, first.pixels().size());
  EXPECT_EQ(same_moved, first.pixels().size()) << "the maps of the light's old place were used";
  EXPECT_GT(changed, first.pixels().size() / 4);
}

// The batched lookups (eight cube sources at a time in AVX2 and four in SSE2 where the machine
// has them) give the single lookup's value to the bit, at points all over the Cornell box, lit
// and shadowed. Batches of 16, 12 and 5 sources take both vector widths and the scalar tail,
// in order and in reverse.
TEST(ShadowMaps, BatchedLookupsAreTheSingleOnes) {
  const Scene cornell = *builtin_scene("cornell");
  const DeltaLights lights = delta_lights_of(cornell.lights, 16);
  const raster::ShadowMaps maps(cornell, lights, 128);
  std::vector<std::uint32_t> sources(lights.size());
  for (std::uint32_t i = 0; i < sources.size(); ++i) sources[i] = i;
  const std::vector<std::uint32_t> reversed(sources.rbegin(), sources.rend());
  Rng rng(3, 1);
  std::size_t lit = 0, dark = 0;
  std::vector<float> batch(sources.size());
  for (int k = 0; k < 2000; ++k) {
    const Vec3 p{556 * rng.next_float(), 548 * rng.next_float(), 559 * rng.next_float()};
    const Vec3 n = normalize(Vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f));
    const int count = k % 3 == 0 ? int(sources.size()) : k % 3 == 1 ? 12 : 5;
    // Consecutive sources load their data, others gather it: every other point takes them
    // in reverse.
    const std::vector<std::uint32_t>& order = k % 2 ? reversed : sources;
    maps.visibility(order.data(), count, p, n, batch.data());
    for (std::uint32_t i = 0; i < std::uint32_t(count); ++i) {
      const float single = maps.visibility(order[i], p, n);
      ASSERT_EQ(batch[i], single) << "point " << k << ", source " << i;
      lit += single == 1, dark += single == 0;
    }
  }
  EXPECT_GT(lit, 1000u);
  EXPECT_GT(dark, 1000u);
}
