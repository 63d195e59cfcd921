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

}  // namespace

TEST(Agreement, GatheredRadiosityMatchesThePathTracerPerSurface) {
  const Scene scene = *builtin_scene("cornell");
  trace::TraceOptions t;
  t.width = t.height = kSize;
  t.spp = 1024;
  // The gather display averages over each pixel's square; the tent filter would reach into the
  // neighbours, and next to the light (radiance 100 times the ceiling's) that alone made the
  // ceiling look 7% darker in the gather image than in the path tracer's.
  t.filter = trace::FilterKind::kBox;
  t.progress = false;
  const Film path = trace::render(scene, t);

  Elements el = make_elements(scene, {.element_size = std::getenv("RADIANT_AGREEMENT_SIZE") ? std::strtof(std::getenv("RADIANT_AGREEMENT_SIZE"), nullptr) : 100.0f});
  SolveOptions so;
  so.hemicube_resolution = 64;
  so.convergence = 1e-3;
  // Two passes of adaptive subdivision: without them the floor elements that straddle the
  // blocks' footprints (dark centroid underneath, visible part lit) darken what the blocks'
  // faces gather, and the tall block comes out 5% dark (docs/radiosity.md).
  const Solution solution = solve_adaptive(el, so, {.passes = 3, .threshold = 0.4});
  std::printf("%zu patches, %zu elements\n", el.patches.size(), el.size());
  DisplayOptions d;
  d.width = d.height = kSize;
  d.spp = 64;
  d.gather_rays = 16;
  const Film gathered = radiosity::render(el, solution, DisplayMode::kGather, d);

  const auto a = per_mesh_means(scene, path), b = per_mesh_means(scene, gathered);
  int compared = 0;
  for (const auto& [mesh, v] : a) {
    if (v.second < 40 || scene.meshes[mesh].area_light >= 0) continue;
    const Rgb pa = v.first, pb = b.at(mesh).first;
    std::printf("%-12s %4d px  path %.4f %.4f %.4f  radiosity %.4f %.4f %.4f  ratio %.4f\n",
                scene.meshes[mesh].name.c_str(), v.second, pa.r, pa.g, pa.b, pb.r, pb.g, pb.b,
                pb.luminance() / pa.luminance());
    EXPECT_NEAR(pb.luminance() / pa.luminance(), 1, 0.02) << scene.meshes[mesh].name;
    ++compared;
  }
  EXPECT_GE(compared, 6);
}
