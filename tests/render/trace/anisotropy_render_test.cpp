// Anisotropic microfacet conductors rendered: both renderers line the roughness up with the
// surface's dpdu, so turning the uvs by 90 degrees turns the highlight with them.

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "radiant/geometry/shapes.h"
#include "radiant/material/conductor_ior.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/trace/trace_renderer.h"
#include "render_test_options.h"
#include "trace_test_scenes.h"

namespace radiant {
namespace {

using test::direct_box_options;
using test::mean_red;
using test::raster_options;

// A 2 x 2 quad facing +z, seen straight down by an orthographic camera (every pixel sees it
// from wo = +z), lit by a distant light of irradiance 1 from `to_light`. `swap_uv`: u runs
// along y and v along x instead of u along x.
Scene lit_metal_quad(const Conductor& metal, Vec3 to_light, bool swap_uv) {
  Scene s;
  TriangleMesh quad = make_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  if (swap_uv)
    for (Vec2& uv : quad.uvs) uv = {uv.y, uv.x};
  test::add_mesh(s, std::move(quad), test::add_material(s, {"metal", metal, true}));
  DistantLight d;
  d.direction = -normalize(to_light);
  d.irradiance = Rgb(1);
  s.lights.push_back(d);
  s.camera = test::camera_at({0, 0, 3}, {0, 0, 0}, 40);
  s.camera.projection = Projection::kOrthographic;
  s.camera.ortho_height = 1;
  return s;
}

// The radiance is f(wo, wi) cos theta_i in the frame x = dpdu. With the light tilted 40
// degrees along world x, wi's local x is sin 40 when dpdu = +x, and its local y is -sin 40
// when dpdu = +y (then the frame's y is n x dpdu = -x). The narrow alpha (0.08) faces the
// light in one layout and the broad one (0.4) in the other: the two radiances differ by
// several times, so a frame that ignored dpdu would fail one of the cases.
TEST(AnisotropicConductorRender, TheHighlightFollowsDpdu) {
  const ConductorIor gold = kConductorIors[0];
  for (const bool beckmann : {false, true}) {
    const Conductor metal{gold.eta, gold.k, 0.08f, beckmann, 0.4f};  // alpha_u, alpha_v
    const float s = std::sin(radians(40)), c = std::cos(radians(40));
    const Vec3 to_light{s, 0, c};
    const Vec3 wo{0, 0, 1};
    const double along_u = metal.eval(wo, {s, 0, c}).r * c;   // the light across the narrow alpha
    const double along_v = metal.eval(wo, {0, -s, c}).r * c;  // across the broad one
    ASSERT_GT(along_v, 2 * along_u) << "the test needs the two layouts to differ";
    for (const bool swap : {false, true}) {
      const Scene scene = lit_metal_quad(metal, to_light, swap);
      const double expected = swap ? along_v : along_u;
      SCOPED_TRACE((beckmann ? "beckmann" : "ggx") + std::string(swap ? ", u along y" : ", u along x"));
      EXPECT_NEAR(mean_red(trace::render(scene, direct_box_options(16, 1))), expected, 1e-3 * expected);
      EXPECT_NEAR(mean_red(raster::render(scene, raster_options(16))), expected, 1e-3 * expected);
    }
  }
}

// Swapping alpha_u and alpha_v is the same as swapping the uvs, in Gouraud shading too (its
// vertex tangents come from the faces' dpdu).
TEST(AnisotropicConductorRender, SwappingTheAlphasEqualsSwappingTheUvs) {
  const ConductorIor copper = kConductorIors[1];
  const Vec3 to_light = normalize(Vec3(0.5f, 0.2f, 1));
  const Conductor a{copper.eta, copper.k, 0.1f, false, 0.3f}, b{copper.eta, copper.k, 0.3f, false, 0.1f};
  for (const ShadingMode mode : {ShadingMode::kPhong, ShadingMode::kGouraud, ShadingMode::kFlat}) {
    const raster::RasterOptions o = raster_options(8, mode);
    const double swapped_uv = mean_red(raster::render(lit_metal_quad(a, to_light, true), o));
    const double swapped_alpha = mean_red(raster::render(lit_metal_quad(b, to_light, false), o));
    const double neither = mean_red(raster::render(lit_metal_quad(a, to_light, false), o));
    EXPECT_NEAR(swapped_uv, swapped_alpha, 1e-4 * swapped_alpha);
    EXPECT_GT(std::abs(neither - swapped_alpha), 0.1 * swapped_alpha);
  }
}

}  // namespace
}  // namespace radiant
