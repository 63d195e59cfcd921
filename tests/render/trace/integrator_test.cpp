// The ray tracer against closed forms: furnace, shadows, convergence, and agreement with the
// rasterizer.

#include "radiant/render/trace/trace_renderer.h"
#include "radiant/scene/camera_rays.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "radiant/image/metrics.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/import/builtin_scenes.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/render/trace/integrator.h"
#include "trace_test_scenes.h"

using namespace radiant;
using namespace radiant::test;
using trace::IntegratorKind;

namespace {

trace::TraceOptions options(int w, int h, int spp, IntegratorKind kind) {
  trace::TraceOptions o;
  o.width = w;
  o.height = h;
  o.spp = spp;
  o.integrator.kind = kind;
  o.progress = false;
  return o;
}

double mean_red(const Film& f) {
  double s = 0;
  for (const Rgb& p : f.pixels()) s += p.r;
  return s / double(f.pixels().size());
}

}  // namespace

TEST(PathTracer, FurnaceInsideAnEmittingSphereConvergesToLeOverOneMinusRho) {
  // PHYSICS.md: inside a closed sphere of albedo rho emitting Le everywhere, L = Le / (1 - rho).
  Scene s;
  s.source = "furnace";
  const auto white = add_material(s, {"grey", Lambert{Rgb(0.8f)}, true});
  add_mesh(s, make_ico_sphere({0, 0, 0}, 1, 3), white);
  make_emitter(s, 0, Rgb(1), true);
  s.camera = camera_at({0.1f, 0.2f, 0.3f}, {1, 0, 0}, 90);
  const Film f = trace::render(s, options(8, 8, 512, IntegratorKind::kPath));
  EXPECT_NEAR(mean_red(f), 5.0, 0.05);
  for (const Rgb& p : f.pixels()) EXPECT_NEAR(p.g, 5.0, 0.5);  // each pixel, with its own noise
}

TEST(PathTracer, DirectLightingInTheFurnaceCountsOneBounce) {
  // Direct lighting sees the emission plus one reflection of it: Le (1 + rho) = 1.8.
  Scene s;
  s.source = "furnace-direct";
  const auto grey = add_material(s, {"grey", Lambert{Rgb(0.8f)}, true});
  add_mesh(s, make_ico_sphere({0, 0, 0}, 1, 3), grey);
  make_emitter(s, 0, Rgb(1), true);
  s.camera = camera_at({0.1f, 0.2f, 0.3f}, {1, 0, 0}, 90);
  const Film f = trace::render(s, options(8, 8, 256, IntegratorKind::kDirect));
  EXPECT_NEAR(mean_red(f), 1.8, 0.018);
}

TEST(Shadows, PointBehindAnOccluderReceivesNothingFromAPointLight) {
  // A floor lit from straight above, with a small square blocker between: the pixel under the
  // blocker is black, one beside it is lit with rho I / (pi h^2).
  Scene s;
  s.source = "shadow";
  const auto m = add_material(s, {"white", Lambert{Rgb(0.5f)}, true});
  add_mesh(s, make_quad({0, 0, 0}, {4, 4}, {0, 0, 1}), m);
  add_mesh(s, make_quad({0, 0, 1}, {0.4f, 0.4f}, {0, 0, 1}), m);
  s.lights.push_back(point_light({0, 0, 2}, Rgb(8)));
  s.camera = camera_at({0.001f, 0.001f, 0.9f}, {0, 0, 0}, 100);  // below the blocker
  for (IntegratorKind kind : {IntegratorKind::kWhitted, IntegratorKind::kDirect, IntegratorKind::kPath}) {
    trace::TraceOptions o = options(65, 65, 1, kind);
    o.filter = trace::FilterKind::kPoint;
    o.integrator.max_depth = 1;  // direct light only, so the shadow is exactly black
    const Film f = trace::render(s, o);
    EXPECT_EQ(f.at(32, 32).r, 0.0f) << int(kind);  // under the blocker: its underside faces the floor
    // Seen at the image corner the floor point is far out; one pixel in from the edge of the
    // blocker's shadow (radius 0.4 on the floor) it is lit.
    const Vec3 dir = CameraRays(s.camera, 65, 65).ray(32.5f, 10.5f).direction;
    const Vec3 p = s.camera.position + dir * (-s.camera.position.z / dir.z);
    ASSERT_GT(std::abs(p.y), 0.45f);
    const float r2 = length_squared(Vec3(0, 0, 2) - p), cosine = 2 / std::sqrt(r2);
    EXPECT_NEAR(f.at(32, 10).r, 0.5f / kPi * 8 * cosine / r2, 1e-4f) << int(kind);
  }
}

TEST(Shadows, AreaLightPenumbraHasThePredictedWidth) {
  // A square light of side a at height H over the floor and a large blocker whose straight
  // edge at x = 0 is at height h. By similar triangles the penumbra on the floor spans
  // x in [-a/2 * h / (H - h), +a/2 * h / (H - h)]: fully shadowed on one side, fully lit
  // (as without the blocker) on the other, half-lit in the middle.
  const float a = 1, H = 2, h = 1, half_width = a / 2 * h / (H - h);  // 0.5
  const float rho = 0.5f, le = 1;
  Scene s;
  s.source = "penumbra";
  const auto floor = add_material(s, {"floor", Lambert{Rgb(rho)}, true});
  const auto black = add_material(s, {"black", Lambert{Rgb(0)}, true});
  add_mesh(s, make_quad({0, 0, 0}, {6, 6}, {0, 0, 1}), floor);
  add_mesh(s, make_quad({-5, 0, h}, {10, 10}, {0, 0, 1}), black);  // covers x < 0
  add_mesh(s, make_quad({0, 0, H}, {a, a}, {0, 0, -1}), black);
  make_emitter(s, 2, Rgb(le), false);
  // The camera looks down at the floor from just below the blocker.
  s.camera = camera_at({0, -0.001f, 0.9f}, {0, 0, 0}, 120);
  // One row of pixels through the penumbra is all the test needs: a 241 x 3 image with a
  // vertical field of view so narrow that the horizontal one is about 120 degrees.
  s.camera.vfov = 2 * std::atan(std::tan(radians(60)) * 3 / 241);
  const int w = 241, hgt = 3, spp = 256;
  trace::TraceOptions o = options(w, hgt, spp, IntegratorKind::kDirect);
  o.filter = trace::FilterKind::kPoint;  // each pixel is the floor point its centre's ray hits
  const Film f = trace::render(s, o);
  const CameraRays rays(s.camera, w, hgt);

  // The closed form. From a floor point p the ray to a light point q crosses the blocker's
  // plane at x = p.x + (q.x - p.x) h / H, so the visible part of the light is the rectangle
  // q.x > -p.x (H - h) / h, clipped to the light. A Lambertian floor under it reflects
  // L = rho / pi * E = rho Le F, F the form factor from p to that rectangle: by corners, with
  // g(x, y) the factor to a rectangle from (0, 0) to (x, y) at height H over p (odd in x and y),
  //   g = 1/(2 pi) (X / sqrt(1+X^2) atan(Y / sqrt(1+X^2)) + Y / sqrt(1+Y^2) atan(X / sqrt(1+Y^2))),
  // X = x / H, Y = y / H.
  auto g = [&](double x, double y) {
    const double X = x / H, Y = y / H, sx = std::sqrt(1 + X * X), sy = std::sqrt(1 + Y * Y);
    return (X / sx * std::atan(Y / sx) + Y / sy * std::atan(X / sy)) / (2 * M_PI);
  };
  auto reflected = [&](Vec3 p, double x_lo) {  // the light's part x > x_lo, seen from p
    const double x0 = std::max<double>(x_lo, -a / 2) - p.x, x1 = a / 2 - p.x;
    const double y0 = -a / 2 - p.y, y1 = a / 2 - p.y;
    if (x1 <= x0) return 0.0;
    return rho * le * (g(x1, y1) - g(x0, y1) - g(x1, y0) + g(x0, y0));
  };
  // Fully lit (x > a/2 h / (H - h)) that is the whole light: 0.0367 under its centre.
  auto unoccluded = [&](Vec3 p) { return reflected(p, -a / 2); };
  auto expected = [&](Vec3 p) { return reflected(p, -p.x * (H - h) / h); };

  // The noise of one 256-spp render, measured: the spread of each pixel over renders with 8
  // other seeds. It must be within what the estimator allows: per camera sample the estimate
  // is the light sample (MIS weight <= 1, value f Le cos cos' A / r^2 <= M = rho Le A / (pi H^2),
  // as cosines <= 1 and r >= H) plus the BSDF sample (power-heuristic weight
  // p_b^2 / (p_b^2 + p_l^2) <= p_b / (2 p_l): at most M / 2), so it lies in [0, 1.5 M] and its
  // standard deviation is at most 0.75 M; over 256 samples at most 0.75 M / 16 = 0.0019.
  // (Sobol's stratification makes it far less: ~1e-5 where lit, ~1e-4 in the penumbra.)
  // Each pixel must be within 5 sigma of the closed form, sigma the largest of its region (the
  // penumbra's varies with how much of the light is hidden), and a region's mean error within
  // 5 sigma / sqrt(pixels); 1e-6 more for the float arithmetic where there is no noise.
  const double bound = 0.75 * rho * le * a * a / (kPi * H * H) / std::sqrt(double(spp));
  const int seeds = 8;
  std::vector<Film> others;
  for (int k = 1; k <= seeds; ++k) {
    o.seed = std::uint64_t(k);
    others.push_back(trace::render(s, o));
  }
  struct Pixel {
    int x;
    Vec3 p;
  };
  struct Region {
    const char* name;
    std::vector<Pixel> pixels;
    double sigma = 0;
  };
  Region lit{"lit", {}}, penumbra{"penumbra", {}}, umbra{"umbra", {}};
  Pixel middle{-1, Vec3(1e9f, 0, 0)};
  for (int x = 0; x < w; ++x) {
    const Vec3 d = rays.ray(float(x) + 0.5f, float(hgt / 2) + 0.5f).direction;
    const Vec3 p = s.camera.position + d * (-s.camera.position.z / d.z);
    if (std::abs(p.x) > 1.2f) continue;
    if (p.x < -half_width - 0.03f) umbra.pixels.push_back({x, p});
    if (p.x > half_width + 0.03f) lit.pixels.push_back({x, p});
    if (std::abs(p.x) < half_width - 0.03f) penumbra.pixels.push_back({x, p});
    if (std::abs(p.x) < std::abs(middle.p.x)) middle = {x, p};
  }
  for (Region* r : {&lit, &penumbra, &umbra}) {
    ASSERT_GT(r->pixels.size(), 40u) << r->name;
    for (const Pixel& px : r->pixels) {
      double mean = 0, squares = 0;
      for (const Film& other : others) mean += other.at(px.x, hgt / 2).r / seeds;
      for (const Film& other : others) squares += std::pow(other.at(px.x, hgt / 2).r - mean, 2);
      r->sigma = std::max(r->sigma, std::sqrt(squares / (seeds - 1)));
    }
    EXPECT_LE(r->sigma, bound) << r->name;
  }
  auto check = [&](const Region& r, auto closed_form) {
    double error_sum = 0;
    for (const Pixel& px : r.pixels) {
      const double v = f.at(px.x, hgt / 2).r, want = closed_form(px.p);
      EXPECT_NEAR(v, want, 5 * r.sigma + 1e-6) << r.name << " at x = " << px.p.x;
      error_sum += v - want;
    }
    const double n = double(r.pixels.size());
    EXPECT_NEAR(error_sum / n, 0, 5 * r.sigma / std::sqrt(n) + 1e-6) << r.name;
  };
  check(umbra, [](Vec3) { return 0.0; });  // no light reaches it at all
  check(lit, unoccluded);                  // the whole light, as without the blocker
  check(penumbra, expected);
  // The middle of the penumbra, under the blocker's edge, sees exactly half of the light.
  ASSERT_LT(std::abs(middle.p.x), 0.01f);
  EXPECT_NEAR(f.at(middle.x, hgt / 2).r, 0.5 * unoccluded(middle.p), 5 * penumbra.sigma + 1e-6);
}

TEST(PathTracer, ErrorFallsAsOneOverRootSpp) {
  // The expected squared error of a Monte Carlo mean falls as 1/N. One render's RMSE at low spp
  // is dominated by rare bright paths, so the mean squared error is averaged over seeds.
  const Scene cornell = *builtin_scene("cornell");
  trace::TraceOptions o = options(24, 24, 2048, IntegratorKind::kPath);
  o.seed = 99;
  const Film reference = trace::render(cornell, o);
  o.sampler = trace::SamplerKind::kIndependent;  // the 1/sqrt(N) law is that of random sampling
  const int spp[2] = {16, 256};
  double e[2] = {0, 0};
  const int seeds = 4;
  for (int i = 0; i < 2; ++i) {
    o.spp = spp[i];
    for (int k = 0; k < seeds; ++k) {
      o.seed = 1000 * std::uint64_t(i) + std::uint64_t(k);
      const double r = rmse(trace::render(cornell, o), reference);
      e[i] += r * r / seeds;
    }
    e[i] = std::sqrt(e[i]);
  }
  // sqrt(256 / 16) = 4, less a little for the reference's own noise.
  EXPECT_GT(e[0] / e[1], 3.0) << e[0] << " " << e[1];
  EXPECT_LT(e[0] / e[1], 5.0) << e[0] << " " << e[1];
}

TEST(PathTracer, StratifiedSobolSamplesBeatIndependentOnesAtEqualCount) {
  const Scene cornell = *builtin_scene("cornell");
  trace::TraceOptions o = options(24, 24, 2048, IntegratorKind::kPath);
  o.seed = 99;
  const Film reference = trace::render(cornell, o);
  o.spp = 64;
  double e[2] = {0, 0};
  for (int k = 0; k < 3; ++k) {
    o.seed = 500 + std::uint64_t(k);
    o.sampler = trace::SamplerKind::kSobol;
    e[0] += rmse(trace::render(cornell, o), reference);
    o.sampler = trace::SamplerKind::kIndependent;
    e[1] += rmse(trace::render(cornell, o), reference);
  }
  EXPECT_LT(e[0], 0.8 * e[1]) << "sobol " << e[0] / 3 << ", independent " << e[1] / 3;
}

TEST(Consistency, DirectLightingMatchesThePhongRasterizerAwayFromSilhouettes) {
  // Same camera, same BSDFs, a point light near the eye (so no terminator is in view) and no
  // shadows in view: the two renderers compute the same integral at the same points.
  Scene s;
  s.source = "consistency";
  const auto shiny = add_material(s, {"shiny", Phong{Rgb(0.5f, 0.3f, 0.2f), Rgb(0.3f), 30}, true});
  const auto matte = add_material(s, {"matte", Lambert{Rgb(0.4f)}, true});
  add_mesh(s, make_uv_sphere({0, 0, 0}, 1, 64, 32), shiny);
  add_mesh(s, make_quad({0, 0, -3}, {20, 20}, {0, 0, 1}), matte);
  s.lights.push_back(point_light({0, 0, 4}, Rgb(30)));  // at the eye: its shadows are hidden
  s.camera = camera_at({0, 0, 4}, {0, 0, 0}, 40);
  const int w = 96, h = 72;
  raster::RasterOptions ro;
  ro.width = w;
  ro.height = h;
  ro.shading = ShadingMode::kPhong;
  const Film raster = raster::render(s, ro);
  trace::TraceOptions to = options(w, h, 1, IntegratorKind::kDirect);
  to.filter = trace::FilterKind::kPoint;
  const Film traced = trace::render(s, to);
  int compared = 0;
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      // Away from the silhouette: skip pixels whose neighbours see the other object.
      const Vec3 d = CameraRays(s.camera, w, h).ray(float(x) + 0.5f, float(y) + 0.5f).direction;
      const float b = dot(s.camera.position, d), c = length_squared(s.camera.position) - 1;
      const float disc = b * b - c;
      if (std::abs(disc) < 0.3f) continue;
      const Rgb r = raster.at(x, y), t = traced.at(x, y);
      for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(t[ch], r[ch], 2e-5f * (1 + r[ch])) << x << "," << y;
      ++compared;
    }
  EXPECT_GT(compared, w * h / 2);
}

TEST(Integrator, CameraSamplesInPacketsGiveWhatEachGivesAlone) {
  // The render loop hands the integrator 16 camera samples at once (their first rays go to
  // Embree as packets); every sample's radiance and the state of its random numbers must be
  // bit-identical to tracing it alone, for every integrator, on scenes with glass, mirrors,
  // metals and several lights.
  for (const char* name : {"cornell", "materials"}) {
    const Scene scene = *builtin_scene(name);
    const trace::EmbreeScene accel(scene);
    const CameraRays camera(scene.camera, 40, 30);
    for (IntegratorKind kind : {IntegratorKind::kPath, IntegratorKind::kDirect, IntegratorKind::kWhitted}) {
      trace::IntegratorSettings settings;
      settings.kind = kind;
      const trace::Integrator integrator(scene, accel, settings);
      int lit = 0;
      for (int start = 0; start < 40 * 30; start += 13) {
        // 1 to 2 packets' worth: the call splits more than one packet's samples itself.
        const int n = 1 + start % (2 * trace::EmbreeScene::kPacket);
        trace::CameraSample batch[2 * trace::EmbreeScene::kPacket];
        for (int i = 0; i < n; ++i) {
          const int p = (start + i / 4) % (40 * 30), x = p % 40, y = p / 40;  // 4 samples per pixel
          batch[i].pixel = std::size_t(p);
          batch[i].sampler = trace::PixelSampler(x, y, std::uint32_t(i % 4), 7, trace::SamplerKind::kSobol);
          batch[i].ray = camera.ray(float(x) + 0.5f, float(y) + 0.5f);
        }
        trace::CameraSample alone[2 * trace::EmbreeScene::kPacket];
        std::copy(batch, batch + n, alone);
        Rgb together[2 * trace::EmbreeScene::kPacket];
        integrator.radiance(batch, n, together);
        for (int i = 0; i < n; ++i) {
          const Rgb single = integrator.radiance(alone[i].ray, alone[i].sampler);
          ASSERT_EQ(together[i], single) << name << " kind " << int(kind) << " sample " << start + i;
          ASSERT_EQ(batch[i].sampler.get_1d(), alone[i].sampler.get_1d());
          lit += !single.is_black();
        }
      }
      EXPECT_GT(lit, 100) << name;
    }
  }
}
