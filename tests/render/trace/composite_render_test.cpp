// Composite materials rendered: a blend of two Lambertian materials shades, in the ray tracer
// (one part per hit) and the rasterizer (parts weighted), as the weighted sum of its parts;
// two-sided composites show their back material from behind.

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "radiant/geometry/shapes.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/trace/trace_renderer.h"
#include "render_test_options.h"
#include "trace_test_scenes.h"

namespace radiant {
namespace {

using test::direct_box_options;
using test::mean_red;
using test::raster_options;

// A quad facing +z, lit head-on by a distant light of irradiance pi from +z, seen from
// `eye_z` (3: the front, -3: the back) orthographically. Materials: 0 red 0.2, 1 red 0.8,
// then `composite`, which the quad wears. Lambert: radiance = albedo (front) for a two-sided
// material, the light falling on the front only.
Scene quad_with(MaterialParts composite, float eye_z = 3, Vec3 light_from = {0, 0, 1}) {
  Scene s;
  test::add_material(s, {"dark", Lambert{Rgb(0.2f)}, true});
  test::add_material(s, {"bright", Lambert{Rgb(0.8f)}, true});
  Material c;
  c.name = "composite";
  c.parts = composite;
  test::add_mesh(s, make_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}), test::add_material(s, std::move(c)));
  DistantLight d;
  d.direction = -normalize(light_from);
  d.irradiance = Rgb(kPi);
  s.lights.push_back(d);
  s.camera = test::camera_at({0, 0, eye_z}, {0, 0, 0}, 40);
  s.camera.projection = Projection::kOrthographic;
  s.camera.ortho_height = 1;
  return s;
}

TEST(CompositeRender, ABlendShadesAsTheWeightedSumOfItsParts) {
  using Kind = MaterialParts::Kind;
  for (const float w : {0.0f, 0.3f, 1.0f}) {
    const Scene s = quad_with({Kind::kBlend, 0, 1, w});
    const double expected = 0.2 * (1 - w) + 0.8 * w;
    SCOPED_TRACE("weight " + std::to_string(w));
    // One part per hit: 32 x 32 pixels x 16 samples, each hit 0.2 or 0.8, so the mean's
    // standard error is 0.3 sqrt(w (1 - w) / 16384) < 0.0012; 0.006 is 5 of them, and far
    // below the 0.18 that a weight read as 1 - w would give at 0.3.
    EXPECT_NEAR(mean_red(trace::render(s, direct_box_options(32, 16))), expected, w == 0 || w == 1 ? 1e-5 : 0.006);
    for (const ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong})
      EXPECT_NEAR(mean_red(raster::render(s, raster_options(16, mode))), expected, 1e-5);
  }
}

// Lit from behind and seen from behind, the back material shows (its own, two-sided).
TEST(CompositeRender, SidesShowTheBackMaterialFromBehind) {
  using Kind = MaterialParts::Kind;
  const Scene front = quad_with({Kind::kSides, 0, 1});
  const Scene back = quad_with({Kind::kSides, 0, 1}, -3, {0, 0, -1});
  EXPECT_NEAR(mean_red(trace::render(front, direct_box_options(8, 1))), 0.2, 1e-5);
  EXPECT_NEAR(mean_red(trace::render(back, direct_box_options(8, 1))), 0.8, 1e-5);
  EXPECT_NEAR(mean_red(raster::render(front, raster_options(16, ShadingMode::kPhong))), 0.2, 1e-5);
  EXPECT_NEAR(mean_red(raster::render(back, raster_options(16, ShadingMode::kPhong))), 0.8, 1e-5);
  EXPECT_NEAR(mean_red(raster::render(back, raster_options(16, ShadingMode::kGouraud))), 0.8, 1e-5);
}

}  // namespace
}  // namespace radiant
