// The engine under the viewer, without a window: a request renders what the command line
// would, a new request cancels the running one at once, and only whole frames of the latest
// request are ever shown.

#include "radiant/live/live_render.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "radiant/import/builtin_scenes.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/render/radiosity/adaptive.h"
#include "radiant/render/radiosity/display.h"
#include "radiant/render/radiosity/repeated_triangles.h"
#include "radiant/render/trace/aovs.h"
#include "radiant/render/trace/trace_renderer.h"

using namespace radiant;
using namespace std::chrono_literals;

namespace {

std::shared_ptr<const Scene> cornell() { return std::make_shared<const Scene>(*builtin_scene("cornell")); }

bool same_pixels(const Film& a, const Film& b) {
  if (a.width() != b.width() || a.height() != b.height()) return false;
  for (std::size_t i = 0; i < a.pixels().size(); ++i)
    if (!(a.pixels()[i] == b.pixels()[i])) return false;
  return true;
}

live::View view_of(live::Mode mode, int w, int h) {
  live::View v;
  v.mode = mode, v.width = w, v.height = h, v.threads = 2;
  return v;
}

}  // namespace

TEST(LiveRender, ARasterRequestIsTheCommandLinesFrame) {
  const auto scene = cornell();
  live::LiveRender engine;
  const std::uint64_t g = engine.request(scene, view_of(live::Mode::kRaster, 48, 40));
  engine.wait_until_idle();
  const std::optional<live::Frame> f = engine.latest_after(0, 0);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->generation, g);
  raster::RasterOptions o = raster::options_from(scene->settings);
  o.width = 48, o.height = 40, o.threads = 2, o.shadows = true, o.supersample = 2;
  EXPECT_TRUE(same_pixels(f->film, raster::render(*scene, o)));
  EXPECT_FALSE(engine.latest_after(g, 0)) << "nothing newer than what was shown";
}

// The path tracer refines a sample per pixel a pass (the window may skip some); the last is
// the one-shot render of the same samples, which takes them in doubling passes.
TEST(LiveRender, ATracerRefinesPassByPassToTheOneShotImage) {
  const auto scene = cornell();
  live::LiveRender engine;
  live::View v = view_of(live::Mode::kPath, 32, 24);
  v.spp = 8;
  const std::uint64_t g = engine.request(scene, v);
  std::uint32_t shown = 0;
  std::vector<std::uint32_t> passes;
  while (shown < 8) {
    if (const auto f = engine.latest_after(g, shown)) {
      EXPECT_EQ(f->generation, g);
      EXPECT_GT(f->spp, shown);
      shown = f->spp;
      passes.push_back(shown);
    } else {
      std::this_thread::sleep_for(1ms);
    }
  }
  engine.wait_until_idle();
  EXPECT_FALSE(engine.busy());
  EXPECT_EQ(passes.back(), 8u);
  for (std::size_t i = 1; i < passes.size(); ++i) EXPECT_GT(passes[i], passes[i - 1]);
  trace::TraceOptions o;
  o.width = 32, o.height = 24, o.threads = 2, o.spp = 8;
  o.integrator.max_depth = scene->settings.max_depth;
  EXPECT_TRUE(same_pixels(engine.latest_after(0, 0)->film, trace::render(*scene, o)));
}

// A change while the path tracer works towards a million samples per pixel: the old render
// stops at its next tile, the new frame comes at once, and no frame of the old request is
// shown after the new one's.
TEST(LiveRender, ANewRequestCancelsTheRunningOneAtOnce) {
  const auto scene = cornell();
  live::LiveRender engine;
  live::View slow = view_of(live::Mode::kPath, 64, 48);
  slow.spp = 1 << 20;
  const std::uint64_t first = engine.request(scene, slow);
  while (!engine.latest_after(first, 0)) std::this_thread::sleep_for(1ms);  // it has started
  const auto changed = std::chrono::steady_clock::now();
  const std::uint64_t second = engine.request(scene, view_of(live::Mode::kRaster, 40, 30));
  engine.wait_until_idle();
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - changed).count();
  EXPECT_LT(waited, 2.0) << "the million-sample render was not cancelled";
  const auto f = engine.latest_after(0, 0);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->generation, second);
  EXPECT_EQ(f->film.width(), 40);
  EXPECT_EQ(f->spp, 0u);
}

// Requests in a burst, of different sizes: every frame shown has its own request's size (no
// torn or mixed frame), generations never go back, and the last request is the one drawn.
TEST(LiveRender, FramesAreWholeAndNeverGoBack) {
  const auto scene = cornell();
  live::LiveRender engine;
  std::uint64_t shown = 0, last = 0;
  for (int k = 0; k < 40; ++k) {
    const int w = 16 + 4 * (k % 5);
    last = engine.request(scene, view_of(k % 3 ? live::Mode::kRaster : live::Mode::kDirect, w, w / 2));
    if (const auto f = engine.latest_after(shown, 0)) {
      EXPECT_GE(f->generation, shown);
      const int expected = 16 + 4 * int((f->generation - 1) % 5);
      EXPECT_EQ(f->film.width(), expected);
      EXPECT_EQ(f->film.height(), expected / 2);
      shown = f->generation;
    }
  }
  engine.wait_until_idle();
  EXPECT_EQ(engine.latest_after(0, 0)->generation, last);
}

// A camera given with the view replaces the scene's, for the same image as a scene with that
// camera; the scene is not copied again for it (a moved camera keeps the shadow maps).
TEST(LiveRender, TheViewsCameraReplacesTheScenes) {
  const auto scene = cornell();
  live::LiveRender engine;
  live::View v = view_of(live::Mode::kRaster, 40, 30);
  engine.request(scene, v);
  v.camera = scene->camera;
  v.camera->position = v.camera->position + Vec3(60, 40, 0);
  const std::uint64_t g = engine.request(scene, v);
  engine.wait_until_idle();
  Scene moved = *scene;
  moved.camera = *v.camera;
  raster::RasterOptions o = raster::options_from(scene->settings);
  o.width = 40, o.height = 30, o.threads = 2, o.shadows = true, o.supersample = 2;
  const auto f = engine.latest_after(g - 1, 0);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->generation, g);
  EXPECT_TRUE(same_pixels(f->film, raster::render(moved, o)));
  EXPECT_FALSE(same_pixels(f->film, raster::render(*scene, o)));
}

// A render that throws (here a camera on its own look-at point) is reported, not fatal, and
// the next request renders.
TEST(LiveRender, AFailedRenderIsReportedAndTheNextOneRuns) {
  const auto scene = cornell();
  live::LiveRender engine;
  live::View v = view_of(live::Mode::kRaster, 24, 16);
  v.camera = scene->camera;
  v.camera->position = v.camera->look_at;
  engine.request(scene, v);
  engine.wait_until_idle();
  const auto failed = engine.failure();
  ASSERT_TRUE(failed);
  EXPECT_NE(failed->message.find("look_at"), std::string::npos) << failed->message;
  EXPECT_FALSE(engine.latest_after(0, 0));
  v.camera.reset();
  const std::uint64_t g = engine.request(scene, v);
  engine.wait_until_idle();
  EXPECT_FALSE(engine.failure());
  ASSERT_TRUE(engine.latest_after(0, 0));
  EXPECT_EQ(engine.latest_after(0, 0)->generation, g);
}

// The AOV modes show the layers as images: albedo as it is, depth scaled to its farthest.
TEST(LiveRender, AovModesShowTheLayers) {
  const auto scene = cornell();
  live::LiveRender engine;
  engine.request(scene, view_of(live::Mode::kAlbedo, 20, 16));
  engine.wait_until_idle();
  const Film albedo = engine.latest_after(0, 0)->film;
  const trace::Aov which[] = {trace::Aov::kAlbedo, trace::Aov::kDepth};
  const std::vector<ExtraChannel> layers = trace::render_aovs(*scene, 20, 16, which, 2);
  float deepest = 0;
  for (const float d : layers[3].values) deepest = std::max(deepest, d);
  for (std::size_t i = 0; i < albedo.pixels().size(); ++i)
    EXPECT_EQ(albedo.pixels()[i], Rgb(layers[0].values[i], layers[1].values[i], layers[2].values[i])) << i;
  engine.request(scene, view_of(live::Mode::kDepth, 20, 16));
  engine.wait_until_idle();
  const Film depth = engine.latest_after(0, 0)->film;
  for (std::size_t i = 0; i < depth.pixels().size(); ++i) EXPECT_FLOAT_EQ(depth.pixels()[i].g, layers[3].values[i] / deepest) << i;
}

// Radiosity is solved once per scene: the frame is the Gouraud display of the hierarchical
// solution, and a camera move draws the same solution again without solving.
TEST(LiveRender, RadiosityIsSolvedOncePerScene) {
  const auto scene = cornell();
  live::LiveRender engine;
  live::View v = view_of(live::Mode::kRadiosity, 32, 24);
  engine.request(scene, v);
  engine.wait_until_idle();
  const auto first = engine.latest_after(0, 0);
  ASSERT_TRUE(first);
  Scene unrepeated = *scene;
  radiosity::drop_repeated_triangles(unrepeated);
  radiosity::Elements elements = radiosity::make_elements(unrepeated, {.power_of_two = true});
  radiosity::SolveOptions solve;
  solve.solver = radiosity::SolverKind::kHierarchical;
  solve.form_factors = radiosity::FormFactorMethod::kRayCast;
  solve.threads = 2;
  const radiosity::Solution solution = radiosity::solve_adaptive(elements, solve, {});
  radiosity::DisplayOptions display;
  display.width = 32, display.height = 24, display.threads = 2, display.supersample = 2;
  EXPECT_TRUE(same_pixels(first->film, radiosity::render(elements, solution, radiosity::DisplayMode::kGouraud, display)));
  v.camera = scene->camera;
  v.camera->position = v.camera->position + Vec3(40, 0, 0);
  engine.request(scene, v);
  engine.wait_until_idle();
  const auto moved = engine.latest_after(first->generation, 0);
  ASSERT_TRUE(moved);
  EXPECT_LT(moved->seconds, 0.5 * first->seconds) << "the solution was solved again for a camera move";
  elements.scene.camera = *v.camera;
  EXPECT_TRUE(same_pixels(moved->film, radiosity::render(elements, solution, radiosity::DisplayMode::kGouraud, display)));
}
