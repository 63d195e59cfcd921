// Normal maps, bump maps and opacity masks rendered, in the ray tracer and the rasterizer,
// against the closed forms of the surfaces they stand for.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "radiant/geometry/shapes.h"
#include "radiant/math/rng.h"
#include "radiant/render/radiosity/display.h"
#include "radiant/render/radiosity/elements.h"
#include "radiant/render/radiosity/solver.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/trace/trace_renderer.h"
#include "render_test_options.h"
#include "trace_test_scenes.h"

namespace radiant {
namespace {

using test::add_material;
using test::add_mesh;
using test::direct_box_options;
using test::mean_green;
using test::raster_options;

constexpr float kAlbedo = 0.5f;

// A 2 x 2 Lambertian quad facing +z (uvs (0,0) to (1,1) along x and y) filling an orthographic
// view, lit by a distant light of irradiance pi arriving from `to_light`: its radiance is
// albedo * max(0, n . to_light) for whatever normal it shades with.
Scene lit_quad(Material material, Vec3 to_light, Vec3 tilt_axis = {0, 1, 0}, float tilt = 0) {
  Scene s;
  TriangleMesh quad = make_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  if (tilt != 0) {  // the geometry itself turned about the axis through the centre
    const Vec3 a = normalize(tilt_axis);
    const float c = std::cos(tilt), sn = std::sin(tilt);
    auto rotate = [&](Vec3 v) { return v * c + cross(a, v) * sn + a * (dot(a, v) * (1 - c)); };
    for (Vec3& p : quad.positions) p = rotate(p);
    for (Vec3& n : quad.normals) n = rotate(n);
  }
  add_mesh(s, std::move(quad), add_material(s, std::move(material)));
  DistantLight d;
  d.direction = -normalize(to_light);
  d.irradiance = Rgb(kPi);
  s.lights.push_back(d);
  s.camera = test::camera_at({0, 0, 3}, {0, 0, 0}, 40);
  s.camera.projection = Projection::kOrthographic;
  s.camera.ortho_height = 1;  // well inside the quad, tilted or not
  return s;
}

Material lambert() { return {"matte", Lambert{Rgb(kAlbedo)}, true}; }

// A normal map encoding a constant tilt of 25 degrees about y shades the flat quad exactly as
// the quad turned by 25 degrees shades, and as the closed form says; likewise about x (the
// green channel, along dpdv).
TEST(NormalMapRender, AConstantTiltShadesLikeTheTiltedPlane) {
  const float tilt = radians(25), s = std::sin(tilt), c = std::cos(tilt);
  const Vec3 to_light = normalize(Vec3(-0.4f, 0.3f, 1));
  struct Case {
    Rgb colour;
    Vec3 normal, axis;
  };
  for (const Case& k : {Case{Rgb((s + 1) / 2, 0.5f, (c + 1) / 2), {s, 0, c}, {0, 1, 0}},
                        Case{Rgb(0.5f, (s + 1) / 2, (c + 1) / 2), {0, s, c}, {-1, 0, 0}}}) {
    Scene mapped = lit_quad(lambert(), to_light);
    mapped.textures.push_back(ConstantTexture{k.colour});
    mapped.materials[0].maps.normal = 0;
    const Scene turned = lit_quad(lambert(), to_light, k.axis, tilt);
    const double expected = kAlbedo * dot(k.normal, to_light);
    EXPECT_NEAR(mean_green(trace::render(mapped, direct_box_options(16, 1))), expected, 1e-4);
    EXPECT_NEAR(mean_green(trace::render(turned, direct_box_options(16, 1))), expected, 1e-4);
    EXPECT_NEAR(mean_green(raster::render(mapped, raster_options(16))), expected, 1e-4);
    EXPECT_NEAR(mean_green(raster::render(turned, raster_options(16))), expected, 1e-4);
  }
}

// A bump map of a linear ramp h = k u (an image, bilinear) tilts the quad by atan(k / 2).
TEST(BumpMapRender, ALinearRampShadesLikeTheTiltedPlane) {
  Film ramp(64, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 64; ++x) ramp.at(x, y) = Rgb((float(x) + 0.5f) / 64);
  ImageTexture t;
  t.image = std::make_shared<const MipMap>(ramp);
  t.wrap = TextureWrap::kClamp;
  const float k = 2 * std::tan(radians(25));
  const Vec3 to_light = normalize(Vec3(-0.4f, 0.3f, 1));
  Scene bumped = lit_quad(lambert(), to_light);
  bumped.textures.push_back(t);
  bumped.materials[0].maps.bump = 0;
  bumped.materials[0].maps.bump_scale = k;
  const Vec3 n{-std::sin(radians(25)), 0, std::cos(radians(25))};
  const double expected = kAlbedo * dot(n, to_light);
  EXPECT_NEAR(mean_green(trace::render(bumped, direct_box_options(16, 1))), expected, 1e-3);
  EXPECT_NEAR(mean_green(raster::render(bumped, raster_options(16))), expected, 1e-3);
}

// A white furnace (an enclosure emitting 1 all round) around a white Lambertian sphere whose
// normal map is noise: bent normals must not make energy (the mean stays at or below 1) nor
// black pixels (the safety rule keeps every normal facing the viewer).
TEST(NormalMapRender, NoisyNormalMapInAWhiteFurnaceGainsNoEnergyAndHasNoBlackPixels) {
  Scene s;
  const auto black = add_material(s, {"black", Lambert{Rgb(0)}, true});
  add_mesh(s, make_ico_sphere({0, 0, 0}, 10, 2), black);
  test::make_emitter(s, 0, Rgb(1), true);
  Film noise(32, 32);
  Rng rng(3);
  for (Rgb& p : noise.pixels()) {
    // Normals up to ~80 degrees off, in every direction.
    const float phi = 2 * kPi * rng.next_float(), theta = radians(80) * std::sqrt(rng.next_float());
    p = Rgb((std::sin(theta) * std::cos(phi) + 1) / 2, (std::sin(theta) * std::sin(phi) + 1) / 2, (std::cos(theta) + 1) / 2);
  }
  ImageTexture t;
  t.image = std::make_shared<const MipMap>(noise);
  t.filter = TextureFilter::kNearest;
  s.textures.push_back(t);
  Material white{"white", Lambert{Rgb(1)}, true};
  white.maps.normal = 0;
  add_mesh(s, make_uv_sphere({0, 0, 0}, 1, 64, 32), add_material(s, white));
  // The whole sphere in view (it subtends asin(1/4) = 14.5 degrees): its rim, seen at grazing
  // angles, is where bent normals face away from the viewer.
  s.camera = test::camera_at({0, 0, 4}, {0, 0, 0}, 36);
  trace::TraceOptions o;
  o.width = o.height = 32;
  o.spp = 64;
  o.progress = false;
  o.integrator.kind = trace::IntegratorKind::kPath;
  const Film f = trace::render(s, o);
  double sum = 0;
  float darkest = 1e9f;
  int n = 0;
  const float focal = 16 / std::tan(radians(18));  // pixels
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const float r = std::hypot(float(x) + 0.5f - 16, float(y) + 0.5f - 16);
      if (std::atan((r + 0.75f) / focal) > std::asin(0.25f)) continue;  // pixels wholly on the sphere
      sum += f.at(x, y).g;
      darkest = std::min(darkest, f.at(x, y).g);
      ++n;
    }
  ASSERT_GT(n, 300);
  EXPECT_LE(sum / n, 1.01);
  EXPECT_GT(sum / n, 0.5);  // and not much is lost either
  EXPECT_GT(darkest, 0.2f);
}

// A screen of opacity 1/2 (a fine 0/1 checkerboard, or a constant 0.5 that stops half the rays
// at random) between a distant light and a floor passes half the light to the floor, in the
// ray tracer and through the rasterizer's shadow maps. The camera sees the floor from below
// the screen, looking up through nothing.
TEST(OpacityMask, AHalfOpaqueScreenPassesHalfTheLight) {
  for (const bool checker : {true, false}) {
    Scene s;
    add_mesh(s, make_quad({-20, -20, 0}, {20, -20, 0}, {20, 20, 0}, {-20, 20, 0}), add_material(s, lambert()));
    Material screen{"screen", Lambert{Rgb(0)}, true};
    screen.maps.opacity = 0;
    if (checker) {
      CheckerTexture holes{Rgb(1), Rgb(0), {}};
      holes.to_uv.a = holes.to_uv.e = 10;  // squares 2 wide: the view spans 4 x 4 of them
      s.textures.push_back(holes);
    } else {
      s.textures.push_back(ConstantTexture{Rgb(0.5f)});
    }
    add_mesh(s, make_quad({-20, -20, 1}, {20, -20, 1}, {20, 20, 1}, {-20, 20, 1}), add_material(s, screen));
    DistantLight d;
    d.direction = {0, 0, -1};
    d.irradiance = Rgb(kPi);
    s.lights.push_back(d);
    s.camera = test::camera_at({0, 0, 0.5f}, {0, 0, 0}, 40);
    s.camera.projection = Projection::kOrthographic;
    s.camera.ortho_height = 8;
    const double expected = kAlbedo * 0.5;
    EXPECT_NEAR(mean_green(trace::render(s, direct_box_options(64, 4))), expected, 0.01) << "checker " << checker;
    raster::RasterOptions r = raster_options(64);
    r.shadows = true;
    r.shadow_map_resolution = 2048;
    EXPECT_NEAR(mean_green(raster::render(s, r)), expected, 0.02) << "checker " << checker;
    // Seen from above through the black screen: the floor shows through half of it. Behind a
    // checkerboard's hole the floor is lit through that same hole (0.5 x the lit floor); a
    // random half of the camera rays meets a floor that a random half of the light reaches
    // (0.25 x the lit floor).
    s.camera.position = {0, 0, 3};
    const double through = kAlbedo * (checker ? 0.5 : 0.25);
    EXPECT_NEAR(mean_green(trace::render(s, direct_box_options(64, 4))), through, 0.01) << "checker " << checker;
    EXPECT_NEAR(mean_green(raster::render(s, r)), through, 0.02) << "checker " << checker;
  }
}

}  // namespace
}  // namespace radiant

namespace radiant {
namespace {

// An emitter whose radiance is a fine checkerboard of 0 and 2 lights a floor like the uniform
// emitter of radiance 1, in the ray tracer (light sampling), the rasterizer (point lights of
// the mean radiance) and radiosity (elements of the mean exitance over them); seen directly,
// a point on it shows its own square's radiance.
TEST(TexturedEmission, AFineCheckerEmitterLightsLikeItsMean) {
  auto scene = [](bool textured) {
    Scene s;
    add_mesh(s, make_quad({-4, -4, 0}, {4, -4, 0}, {4, 4, 0}, {-4, 4, 0}), add_material(s, lambert()));
    const auto black = add_material(s, {"black", Lambert{Rgb(0)}, true});
    add_mesh(s, make_quad({-1, -1, 2}, {-1, 1, 2}, {1, 1, 2}, {1, -1, 2}), black);  // facing down
    Emission e{.radiance = Rgb(1)};
    if (textured) {  // radiance 0.5 times squares of 0 and 4: 0 or 2, mean 1
      e.radiance = Rgb(0.5f);
      CheckerTexture checks{Rgb(0), Rgb(4), {}};
      checks.to_uv.a = checks.to_uv.e = 16;
      e.texture = std::make_shared<const Texture>(checks);
    }
    attach_area_light(s.meshes[1], 1, e, s.lights);
    s.camera = test::camera_at({0, 0, 1}, {0, 0, 0}, 40);
    s.camera.projection = Projection::kOrthographic;
    s.camera.ortho_height = 1;
    return s;
  };
  const Scene uniform = scene(false), textured = scene(true);
  const double lit = mean_green(trace::render(uniform, direct_box_options(16, 256)));
  ASSERT_GT(lit, 0.05);
  EXPECT_NEAR(mean_green(trace::render(textured, direct_box_options(16, 256))), lit, 0.015 * lit);  // ~4 sigma
  raster::RasterOptions r = raster_options(16);
  EXPECT_NEAR(mean_green(raster::render(textured, r)), mean_green(raster::render(uniform, r)), 0.01 * lit);
  // Radiosity: each emitting element's exitance is the texture's mean over it.
  auto radiosity_floor = [](const Scene& s) {
    radiosity::Elements el = radiosity::make_elements(s, {.element_size = 0.5f});
    radiosity::SolveOptions so;
    so.hemicube_resolution = 32;
    const radiosity::Solution solution = radiosity::solve(el, so);
    radiosity::DisplayOptions d;
    d.width = d.height = 16;
    d.progress = false;
    return mean_green(radiosity::render(el, solution, radiosity::DisplayMode::kFlat, d));
  };
  const double uniform_floor = radiosity_floor(uniform);
  ASSERT_GT(uniform_floor, 0.05);
  EXPECT_NEAR(radiosity_floor(textured), uniform_floor, 0.01 * uniform_floor);
  // Seen from below, the emitter shows its squares: 0 or 2, and 1 on average.
  Scene looking_up = textured;
  looking_up.camera = test::camera_at({0, 0, 1}, {0, 0, 2}, 40);
  looking_up.camera.projection = Projection::kOrthographic;
  looking_up.camera.ortho_height = 2;
  trace::TraceOptions point = direct_box_options(64, 1);
  point.filter = trace::FilterKind::kBox;
  point.filter_textures = false;
  const Film seen = trace::render(looking_up, point);
  EXPECT_NEAR(mean_green(seen), 1, 0.05);
  int dark = 0, bright = 0;
  for (const Rgb& p : seen.pixels()) {
    dark += p.g < 0.01f;
    bright += p.g > 1.99f;
  }
  EXPECT_GT(dark, 1000);
  EXPECT_GT(bright, 1000);
}

}  // namespace
}  // namespace radiant
