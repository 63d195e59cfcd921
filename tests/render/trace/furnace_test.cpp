// Furnace tests: inside an enclosure that emits radiance 1 everywhere and reflects nothing,
// every direction brings radiance 1. A convex Lambertian object of albedo rho then shows rho,
// a perfect mirror and a glass sphere show exactly 1: any energy lost or made is visible.

#include "radiant/render/trace/trace_renderer.h"

#include <gtest/gtest.h>

#include "radiant/scene/camera_rays.h"
#include "trace_test_scenes.h"

using namespace radiant;
using namespace radiant::test;

namespace {

// An emitting, black enclosure (the uniform "sky" of radiance 1) around `object`, seen by a
// camera that looks straight at the object's centre and sees only it in the middle pixels.
Scene furnace_with(TriangleMesh object, Material material) {
  Scene s;
  s.source = "furnace";
  const auto sky = add_material(s, {"black", Lambert{Rgb(0)}, true});
  const auto m = add_material(s, std::move(material));
  add_mesh(s, make_ico_sphere({0, 0, 0}, 10, 2), sky);
  make_emitter(s, 0, Rgb(1), true);
  add_mesh(s, std::move(object), m);
  s.camera = camera_at({0, 0, 4}, {0, 0, 0}, 20);  // the unit sphere spans the middle of the view
  return s;
}

// Mean of the centre pixels (well inside the object's outline).
Rgb centre_mean(const Film& f) {
  Rgb sum(0);
  int n = 0;
  for (int y = f.height() / 2 - 3; y < f.height() / 2 + 3; ++y)
    for (int x = f.width() / 2 - 3; x < f.width() / 2 + 3; ++x, ++n) sum += f.at(x, y);
  return sum / float(n);
}

trace::TraceOptions options(int spp) {
  trace::TraceOptions o;
  o.width = 24;
  o.height = 24;
  o.spp = spp;
  o.progress = false;
  o.integrator.kind = trace::IntegratorKind::kPath;
  return o;
}

}  // namespace

TEST(Furnace, ConvexLambertianObjectUnderUniformLightShowsItsAlbedo) {
  const Scene s = furnace_with(make_ico_sphere({0, 0, 0}, 1, 3), {"grey", Lambert{Rgb(0.3f, 0.6f, 0.9f)}, true});
  const Rgb c = centre_mean(trace::render(s, options(256)));
  EXPECT_NEAR(c.r, 0.3f, 0.006f);
  EXPECT_NEAR(c.g, 0.6f, 0.012f);
  EXPECT_NEAR(c.b, 0.9f, 0.018f);
}

TEST(Furnace, PerfectMirrorSphereShowsExactlyOne) {
  const Scene s = furnace_with(make_ico_sphere({0, 0, 0}, 1, 3), {"mirror", Mirror{Rgb(1)}, true});
  const Rgb c = centre_mean(trace::render(s, options(16)));
  EXPECT_NEAR(c.g, 1.0f, 1e-4f);  // no noise: every path reaches the emitter
}

TEST(Furnace, GlassSphereNeitherLosesNorMakesLight) {
  // Reflection, refraction, total internal reflection and the 1/eta^2 radiance scaling on the
  // way in and out must all balance to exactly 1.
  const Scene s = furnace_with(make_ico_sphere({0, 0, 0}, 1, 4), {"glass", Dielectric{1.5f}, false});
  const Rgb c = centre_mean(trace::render(s, options(256)));
  EXPECT_NEAR(c.g, 1.0f, 0.01f);
}

TEST(Mirror, TheReflectedObjectAppearsAtThePredictedPixel) {
  // A mirror floor z = 0 and a small bright emitter at height 1: the camera sees its image at
  // the projection of the emitter's mirror image (z = -1).
  Scene s;
  s.source = "mirror";
  const auto mirror = add_material(s, {"mirror", Mirror{Rgb(1)}, true});
  const auto black = add_material(s, {"black", Lambert{Rgb(0)}, true});
  add_mesh(s, make_quad({0, 0, 0}, {20, 20}, {0, 0, 1}), mirror);
  const Vec3 lamp{0.7f, 0.4f, 1};
  add_mesh(s, make_ico_sphere(lamp, 0.05f, 2), black);
  make_emitter(s, 1, Rgb(5), false);
  s.camera = camera_at({0, -3, 2}, {0.5f, 0, 0}, 50);
  const int w = 160, h = 120;
  trace::TraceOptions o;
  o.width = w;
  o.height = h;
  o.spp = 1;
  o.filter = trace::FilterKind::kPoint;
  o.progress = false;
  o.integrator.kind = trace::IntegratorKind::kWhitted;
  const Film f = trace::render(s, o);
  const Vec2 image = s.camera.project_to_raster({lamp.x, lamp.y, -lamp.z}, w, h);
  const Vec2 direct = s.camera.project_to_raster(lamp, w, h);
  EXPECT_FLOAT_EQ(f.at(int(image.x), int(image.y)).r, 5.0f);   // the reflection, through a perfect mirror
  EXPECT_FLOAT_EQ(f.at(int(direct.x), int(direct.y)).r, 5.0f); // the lamp itself
  // Between them, only the mirror reflecting black: nothing.
  const int mx = int((image.x + direct.x) / 2), my = int((image.y + direct.y) / 2);
  EXPECT_EQ(f.at(mx, my).r, 0.0f);
}

TEST(Furnace, ConvexObjectUnderAUniformEnvironmentShowsItsAlbedo) {
  // The same furnace with the light at infinity: a constant environment map of radiance 1.
  // Exercises escaping rays and MIS against the environment's sampling density.
  Scene s;
  s.source = "environment furnace";
  const auto grey = add_material(s, {"grey", Lambert{Rgb(0.5f, 0.7f, 0.9f)}, true});
  add_mesh(s, make_ico_sphere({0, 0, 0}, 1, 3), grey);
  Film map(16, 8);
  for (Rgb& p : map.pixels()) p = Rgb(1);
  s.lights.push_back(EnvironmentLight::from_image(map));
  s.camera = camera_at({0, 0, 4}, {0, 0, 0}, 20);
  for (auto kind : {trace::IntegratorKind::kDirect, trace::IntegratorKind::kPath}) {
    trace::TraceOptions o = options(256);
    o.integrator.kind = kind;
    const Rgb c = centre_mean(trace::render(s, o));
    EXPECT_NEAR(c.r, 0.5f, 0.01f) << int(kind);
    EXPECT_NEAR(c.b, 0.9f, 0.018f) << int(kind);
  }
}

TEST(Furnace, FloorUnderTheUniformSkyHemisphereShowsItsAlbedo) {
  // E = pi L on a horizontal surface (PHYSICS.md), so L_out = rho E / pi = rho.
  Scene s;
  s.source = "sky floor";
  const auto floor = add_material(s, {"floor", Lambert{Rgb(0.6f)}, true});
  add_mesh(s, make_quad({0, 0, 0}, {10, 10}, {0, 1, 0}), floor);
  SkyLight sky;
  sky.zenith_radiance = Rgb(1);
  s.lights.push_back(sky);
  s.camera = camera_at({0, 2, 0.5f}, {0, 0, 0}, 30);
  trace::TraceOptions o = options(64);
  o.integrator.kind = trace::IntegratorKind::kDirect;
  const Rgb c = centre_mean(trace::render(s, o));
  EXPECT_NEAR(c.g, 0.6f, 0.006f);
}
