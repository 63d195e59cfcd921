// The radiosity solution shown by final gather against the path tracer on the diffuse Cornell
// box: the mean radiance over every surface the camera sees (each wall, the blocks) agrees.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "radiant/render/radiosity/adaptive.h"
#include "radiant/render/radiosity/display.h"
#include "radiant/import/builtin_scenes.h"
#include "radiant/scene/camera_rays.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/render/trace/trace_renderer.h"

using namespace radiant;
using namespace radiant::radiosity;

namespace {

constexpr int kSize = 48;

// Mean radiance per mesh, over the pixels whose centre ray hits that mesh.
std::map<std::uint32_t, std::pair<Rgb, int>> per_mesh_means(const Scene& scene, const Film& film) {
  const trace::EmbreeScene accel(scene);
  const CameraRays rays(scene.camera, film.width(), film.height());
  std::map<std::uint32_t, std::pair<Rgb, int>> out;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      // Only pixels whose whole footprint sees the same mesh: corners and centre agree.
      std::optional<std::uint32_t> mesh;
      bool same = true;
      for (const Vec2 o : {Vec2(0.5f, 0.5f), Vec2(0.01f, 0.01f), Vec2(0.99f, 0.01f), Vec2(0.01f, 0.99f), Vec2(0.99f, 0.99f)}) {
        const auto h = accel.intersect(rays.ray(float(x) + o.x, float(y) + o.y));
        if (!h || (mesh && *mesh != h->mesh)) same = false;
        if (h && !mesh) mesh = h->mesh;
      }
      if (!same || !mesh) continue;
      auto& [sum, n] = out[*mesh];
      sum += film.at(x, y);
      ++n;
    }
  for (auto& [m, v] : out) v.first = v.first / float(v.second);
  return out;
}

// The path tracer's image of the diffuse box, rendered once for every test here.
const Film& path_traced(const Scene& scene) {
  static const Film film = [&] {
    trace::TraceOptions t;
    t.width = t.height = kSize;
    t.spp = 1024;
    // The gather display averages over each pixel's square; the tent filter would reach into
    // the neighbours, and next to the light (radiance 100 times the ceiling's) that alone made
    // the ceiling look 7% darker in the gather image than in the path tracer's.
    t.filter = trace::FilterKind::kBox;
    t.progress = false;
    return trace::render(scene, t);
  }();
  return film;
}

// Every surface the camera sees well (40 pixels or more), the light excepted: the radiosity
// image's mean over it within `tolerance` of the path tracer's.
void expect_agreement(const Scene& scene, const Film& radiosity, double tolerance) {
  const auto a = per_mesh_means(scene, path_traced(scene)), b = per_mesh_means(scene, radiosity);
  int compared = 0;
  for (const auto& [mesh, v] : a) {
    if (v.second < 40 || scene.meshes[mesh].area_light >= 0) continue;
    const Rgb pa = v.first, pb = b.at(mesh).first;
    std::printf("%-12s %4d px  path %.4f %.4f %.4f  radiosity %.4f %.4f %.4f  ratio %.4f\n",
                scene.meshes[mesh].name.c_str(), v.second, pa.r, pa.g, pa.b, pb.r, pb.g, pb.b,
                pb.luminance() / pa.luminance());
    EXPECT_NEAR(pb.luminance() / pa.luminance(), 1, tolerance) << scene.meshes[mesh].name;
    ++compared;
  }
  EXPECT_GE(compared, 6);
}

Film displayed(const Elements& el, const Solution& solution, DisplayMode mode) {
  DisplayOptions d;
  d.width = d.height = kSize;
  d.spp = 64;
  d.gather_rays = 16;
  return radiosity::render(el, solution, mode, d);
}

}  // namespace

TEST(Agreement, GatheredRadiosityMatchesThePathTracerPerSurface) {
  const Scene scene = *builtin_scene("cornell");
  Elements el = make_elements(scene, {.element_size = std::getenv("RADIANT_AGREEMENT_SIZE") ? std::strtof(std::getenv("RADIANT_AGREEMENT_SIZE"), nullptr) : 100.0f});
  SolveOptions so;
  so.hemicube_resolution = 64;
  so.convergence = 1e-3;
  // Two passes of adaptive subdivision: without them the floor elements that straddle the
  // blocks' footprints (dark centroid underneath, visible part lit) darken what the blocks'
  // faces gather, and the tall block comes out 5% dark (docs/radiosity.md).
  const Solution solution = solve_adaptive(el, so, {.passes = 3, .threshold = 0.4});
  std::printf("%zu patches, %zu elements\n", el.patches.size(), el.size());
  expect_agreement(scene, displayed(el, solution, DisplayMode::kGather), 0.02);
}

// Hierarchical radiosity, shown both ways: through the final gather, and as its own element
// radiosities (flat), where every error of the links shows (3552 elements).
TEST(Agreement, HierarchicalRadiosityMatchesThePathTracerPerSurface) {
  const Scene scene = *builtin_scene("cornell");
  const Elements el = make_elements(scene, {.element_size = 80, .power_of_two = true});
  SolveOptions so;
  so.solver = SolverKind::kHierarchical;
  so.convergence = 1e-4;
  // At the default 0.01 the worst surface is 2.3% off (the short block, through the gather);
  // at 0.003, 1.7%.
  so.link_tolerance = 0.003;
  const Solution solution = solve(el, so);
  std::printf("%zu elements, %zu links, %zu sweeps\n", el.size(), solution.links, solution.steps);
  expect_agreement(scene, displayed(el, solution, DisplayMode::kGather), 0.02);
  expect_agreement(scene, displayed(el, solution, DisplayMode::kFlat), 0.02);
}
