// The ray tracer through a thin lens and an orthographic camera, against closed forms.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "radiant/geometry/shapes.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/trace/trace_renderer.h"
#include "render_test_options.h"
#include "trace_test_scenes.h"

namespace radiant {
namespace {

using test::add_material;
using test::add_mesh;
using test::make_emitter;

// An emitting half-plane x < 0 at depth z (radiance 1), seen by a camera at the origin looking
// down -z; nothing else.
Scene edge_at(float z, float lens_radius, float focus, float vfov_degrees) {
  Scene s;
  const auto black = add_material(s, {"black", Lambert{Rgb(0)}, true});
  add_mesh(s, make_quad({-1000, -1000, z}, {0, -1000, z}, {0, 1000, z}, {-1000, 1000, z}), black);
  make_emitter(s, 0, Rgb(1), false);
  s.camera = test::camera_at({0, 0, 0}, {0, 0, -1}, vfov_degrees);
  s.camera.lens_radius = lens_radius;
  s.camera.focus_distance = focus;
  return s;
}

Film render_emission(const Scene& s, int width, int height, int spp) {
  return trace::render(s, test::direct_box_options(width, height, spp));
}

// What a pixel x pixels right of the edge's image sees of the bright half-plane, when each
// scene point spreads over a disk of `radius` pixels: the part of the disk beyond x from its
// centre, (acos t - t sqrt(1 - t^2)) / pi with t = x / radius.
double bright_fraction(double x, double radius) {
  const double t = std::clamp(x / radius, -1.0, 1.0);
  return (std::acos(t) - t * std::sqrt(1 - t * t)) / kPi;
}

// Out of focus, an edge spreads over the thin-lens blur circle: for depth z, focus f and lens
// radius A, its diameter on the image is 2 A |1/f - 1/z| in units of the image plane at unit
// distance. The row across the edge matches that disk's edge-spread function, box-filtered
// over each pixel; in focus the edge stays within a pixel.
TEST(ThinLens, AnEdgeOffFocusSpreadsOverTheBlurCircleOfTheThinLensFormula) {
  constexpr int kWidth = 96, kHeight = 8;
  const float z = 10, f = 5, lens = 0.5f, vfov = 2.5f;  // a narrow view: the blur spans pixels
  const double pixels_per_unit = kHeight / (2 * std::tan(radians(vfov) / 2));
  const double radius = lens * std::abs(1 / f - 1 / z) * pixels_per_unit;  // ~8.9 pixels
  const Film blurred = render_emission(edge_at(-z, lens, f, vfov), kWidth, kHeight, 1024);
  double worst = 0;
  for (int x = 0; x < kWidth; ++x) {
    // The edge is the image's centre column line; average the ESF over the pixel.
    double expected = 0;
    for (int k = 0; k < 16; ++k) expected += bright_fraction(x + (k + 0.5) / 16 - kWidth / 2.0, radius) / 16;
    double measured = 0;
    for (int y = 0; y < kHeight; ++y) measured += blurred.at(x, y).r / kHeight;
    worst = std::max(worst, std::abs(measured - expected));
  }
  // 8192 samples a column: noise well under 0.01; a blur circle 5% too wide or narrow is 0.015 off.
  EXPECT_LT(worst, 0.01) << "blur radius " << radius;
  // The same edge on the plane in focus: one pixel wide, whatever the lens.
  const Film sharp = render_emission(edge_at(-f, lens, f, vfov), kWidth, kHeight, 64);
  for (int x = 0; x < kWidth; ++x) {
    const float v = sharp.at(x, kHeight / 2).r;
    if (x < kWidth / 2 - 1) {
      EXPECT_NEAR(v, 1, 1e-4f) << x;
    } else if (x > kWidth / 2) {
      EXPECT_NEAR(v, 0, 1e-4f) << x;
    }
  }
}

// An orthographic camera: a unit square fills the same pixels at any distance, in the ray
// tracer and the rasterizer alike.
TEST(Orthographic, ASquareKeepsItsSizeAtAnyDistanceInBothRenderers) {
  for (float z : {-2.f, -30.f}) {
    Scene s;
    const auto black = add_material(s, {"black", Lambert{Rgb(0)}, true});
    add_mesh(s, make_quad({-0.5f, -0.5f, z}, {0.5f, -0.5f, z}, {0.5f, 0.5f, z}, {-0.5f, 0.5f, z}), black);
    make_emitter(s, 0, Rgb(1), false);
    s.camera = test::camera_at({0, 0, 0}, {0, 0, -1}, 40);
    s.camera.projection = Projection::kOrthographic;
    s.camera.ortho_height = 2;  // the square covers half the view's height: 16 of 32 pixels
    const Film traced = render_emission(s, 32, 32, 16);
    const Film drawn = raster::render(s, test::raster_options(32));  // no supersampling, no shadows
    int lit_traced = 0, lit_drawn = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        lit_traced += traced.at(x, y).r > 0.5f;
        lit_drawn += drawn.at(x, y).r > 0.5f;
        EXPECT_EQ(traced.at(x, y).r > 0.5f, drawn.at(x, y).r > 0.5f) << x << ", " << y << " at z " << z;
      }
    EXPECT_EQ(lit_traced, 16 * 16) << z;
    EXPECT_EQ(lit_drawn, 16 * 16) << z;
  }
}

}  // namespace
}  // namespace radiant
