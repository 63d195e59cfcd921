// Textured surfaces rendered: the mean of a checkerboard in both renderers, and filtering over
// the pixel's ray cone at a grazing angle.

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/geometry/shapes.h"
#include "radiant/image/metrics.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/trace/trace_renderer.h"
#include "render_test_options.h"
#include "trace_test_scenes.h"

namespace radiant {
namespace {

using test::direct_box_options;
using test::mean_green;

using test::add_material;
using test::add_mesh;

// A Lambertian quad textured with `checks` (color0 0.8, color1 0.2), lit head-on by a distant
// light of irradiance pi: its radiance is its albedo.
Scene checker_plane(TriangleMesh quad, float checks_per_unit, Vec3 light_direction) {
  Scene s;
  CheckerTexture t{Rgb(0.8f), Rgb(0.2f), {}};
  t.to_uv.a = t.to_uv.e = checks_per_unit / 2;  // two squares per period
  s.textures.push_back(t);
  Material m{"checks", Lambert{Rgb(0.5f)}, true};
  m.maps.reflectance = 0;
  add_mesh(s, std::move(quad), add_material(s, m));
  DistantLight d;
  d.direction = light_direction;
  d.irradiance = Rgb(kPi);
  s.lights.push_back(d);
  return s;
}

// Seen whole, the checkerboard's mean is its colours' mean, 0.5, in both renderers.
TEST(TexturedRender, ACheckerboardPlaneAveragesToItsAnalyticMean) {
  Scene s = checker_plane(make_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}), 16, {0, 0, -1});
  s.camera = test::camera_at({0, 0, 3}, {0, 0, 0}, 40);
  s.camera.projection = Projection::kOrthographic;
  s.camera.ortho_height = 2;  // the view is the quad
  EXPECT_NEAR(mean_green(trace::render(s, direct_box_options(64, 64, 4))), 0.5, 1e-3);
  raster::RasterOptions r;
  r.width = r.height = 64;
  r.progress = false;
  EXPECT_NEAR(mean_green(raster::render(s, r)), 0.5, 1e-3);
  // Untextured, the stand-in colour is the material's own.
  s.materials[0].maps.reflectance = -1;
  EXPECT_NEAR(mean_green(trace::render(s, direct_box_options(16, 16, 1))), 0.5, 1e-3);
}

// A fine checkerboard receding to the horizon: one lookup at each pixel's centre, filtered
// over the pixel's footprint, comes close to the converged image (1024 point samples over
// each pixel's box); unfiltered, the same lookups alias badly.
TEST(TexturedRender, FilteringOverTheRayConeConvergesAtOneSamplePerPixel) {
  Scene s = checker_plane(make_quad({-50, 0, 50}, {50, 0, 50}, {50, 0, -50}, {-50, 0, -50}), 40, normalize(Vec3(0, -1, 0)));
  s.camera = test::camera_at({0, 1, 3}, {0, 0.6f, 0}, 50);
  const Film reference = [&] {
    trace::TraceOptions o = direct_box_options(64, 48, 1024);
    o.filter_textures = false;
    return trace::render(s, o);
  }();
  // One sample at each pixel's centre: the texture filter does all the anti-aliasing.
  trace::TraceOptions filtered = direct_box_options(64, 48, 1);
  filtered.filter = trace::FilterKind::kPoint;
  trace::TraceOptions point = filtered;
  point.filter_textures = false;
  const double rmse_filtered = rmse(trace::render(s, filtered), reference);
  const double rmse_point = rmse(trace::render(s, point), reference);
  // Measured (2026-12-18): 0.028 filtered, 0.099 point lookups.
  EXPECT_LT(rmse_filtered, 0.04) << "point lookups: " << rmse_point;
  EXPECT_GT(rmse_point, 0.06);
  EXPECT_GT(rmse_point, 2.5 * rmse_filtered);
}

}  // namespace
}  // namespace radiant

namespace radiant {
namespace {

// Inside a closed sphere emitting 1 everywhere whose albedo is a fine image of 0.5 and 0.9
// texels (mean 0.7), every bounce lands on a uniformly random point, so the light converges to
// Le / (1 - mean) = 1 / 0.3 (PHYSICS.md's furnace). The lookups after the first bounce are
// coarse (one bilinear probe in a coarse MIP level): they must keep the texture's mean, with
// filtering on as with it off.
TEST(TexturedRender, CoarseLookupsAfterABounceKeepTheTexturesMean) {
  Film texels(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) texels.at(x, y) = Rgb((x + y) % 2 == 0 ? 0.5f : 0.9f);
  Scene s;
  ImageTexture t;
  t.image = std::make_shared<const MipMap>(texels);
  s.textures.push_back(t);
  Material m{"speckled", Lambert{Rgb(0.7f)}, true};
  m.maps.reflectance = 0;
  add_mesh(s, make_uv_sphere({0, 0, 0}, 1, 64, 32), add_material(s, m));
  test::make_emitter(s, 0, Rgb(1), true);
  s.camera = test::camera_at({0.1f, 0.2f, 0.3f}, {1, 0, 0}, 90);
  for (const bool filtered : {true, false}) {
    trace::TraceOptions o;
    o.width = o.height = 8;
    o.spp = 1024;
    o.progress = false;
    o.integrator.kind = trace::IntegratorKind::kPath;
    o.filter_textures = filtered;
    EXPECT_NEAR(mean_green(trace::render(s, o)), 1 / 0.3, 0.06) << "filtered " << filtered;
  }
}

}  // namespace
}  // namespace radiant
