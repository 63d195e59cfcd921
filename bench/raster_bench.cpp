// Frame time of the rasterizer (raster::render): project, clip, bin, scan-convert, shade.
//
// Two scenes, each built once before any timing:
//   cornell  the built-in Cornell box (36 triangles) at 1024x1024: bound by fill, shading and
//            touching the frame buffers.
//   sphere   a uv sphere of 1000 segments x 501 rings = exactly 1,000,000 triangles, Phong
//            material, lit by one point and one distant light, at 1920x1080: geometry-bound
//            (half the triangles face away; about 11% cover no pixel centre).
// Each runs in every shading mode (flat, gouraud, phong) with 1 and 2 threads, each frame from
// scratch and in a steady state (one RasterContext drawing frame after frame: "_steady").
//
// Reported: wall-clock time per frame (UseRealTime, ms) and triangles submitted per second
// ("tri/s", a rate over the scene's triangle count, culled ones included).
//
// Run: ./raster_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

#include "radiant/render/raster/raster_context.h"
#include "radiant/render/raster/raster_renderer.h"
#include "radiant/import/builtin_scenes.h"
#include "radiant/geometry/shapes.h"

namespace {

using namespace radiant;

constexpr int kSphereSegments = 1000;
constexpr int kSphereRings = 501;  // 2 * 1000 * (501 - 1) = 1,000,000 triangles

const Scene& cornell_scene() {
  static const Scene scene = [] {
    std::optional<Scene> s = builtin_scene("cornell");
    if (!s) {
      std::fprintf(stderr, "raster_bench: no built-in scene \"cornell\"\n");
      std::exit(1);
    }
    return std::move(*s);
  }();
  return scene;
}

const Scene& sphere_scene() {
  static const Scene scene = [] {
    Scene s;
    s.source = "bench:uv-sphere-1M";
    Material m;
    m.name = "phong";
    Phong phong;
    phong.kd = Rgb(0.5f);
    phong.ks = Rgb(0.3f);
    phong.exponent = 40;
    m.bsdf = phong;
    s.materials.push_back(m);
    TriangleMesh mesh = make_uv_sphere({0, 0, 0}, 1, kSphereSegments, kSphereRings);
    assign_material(mesh, 0);
    s.meshes.push_back(std::move(mesh));
    PointLight point;
    point.position = {2, 3, 4};
    point.intensity = Rgb(20);
    s.lights.push_back(point);
    DistantLight distant;
    distant.direction = normalize(Vec3(1, -1, -0.5f));
    distant.irradiance = Rgb(0.5f);
    s.lights.push_back(distant);
    // The sphere fills most of the frame's height.
    s.camera.position = {0, 0, 3.2f};
    s.camera.look_at = {0, 0, 0};
    s.camera.vfov = radians(40);
    s.camera.near = 0.1f;
    s.camera.far = 100;
    return s;
  }();
  return scene;
}

// kCornellShadowed: the Cornell box at 512x512 as `radiant render cornell` draws it by
// default: shadow maps from the 16 point samples of its area light (80 maps of 512^2) and
// 2 x 2 multisampling (issue 17's 30 ms target). Its steady state keeps the maps (the lights
// do not move).
enum SceneId : int { kCornell = 0, kSphere = 1, kCornellShadowed = 2 };

// steady: frames drawn by one RasterContext, after two frames outside the timing (what a viewer
// or a frame loop gets: no fresh memory, back faces of closed meshes culled); otherwise each
// frame from scratch, as one `radiant render` does.
void BM_Raster(benchmark::State& state, SceneId id, ShadingMode mode, int threads, bool steady) {
  const Scene& scene = id == kSphere ? sphere_scene() : cornell_scene();
  raster::RasterOptions options;
  options.width = id == kCornell ? 1024 : id == kSphere ? 1920 : 512;
  options.height = id == kCornell ? 1024 : id == kSphere ? 1080 : 512;
  options.shading = mode;
  options.threads = threads;
  if (id == kCornellShadowed) {
    options.shadows = true;
    options.supersample = 2;
  }
  const double triangles = double(scene.triangle_count());

  raster::RasterContext context;
  if (steady)  // the first frame fills the buffers, the second learns which meshes are closed
    for (int warm = 0; warm < 2; ++warm) context.render(scene, options);
  for (auto _ : state) {
    if (steady) {
      const Film& film = context.render(scene, options);
      benchmark::DoNotOptimize(film.pixels().data());
    } else {
      Film film = raster::render(scene, options);
      benchmark::DoNotOptimize(film.pixels().data());
    }
    benchmark::ClobberMemory();
  }
  state.counters["triangles"] = triangles;
  state.counters["tri/s"] = benchmark::Counter(triangles, benchmark::Counter::kIsIterationInvariantRate);
}

// One case per scene, shading mode and thread count, named e.g. sphere1M_1920x1080/phong/threads:2.
[[maybe_unused]] const bool registered = [] {
  for (int scene : {kCornell, kSphere, kCornellShadowed})
    for (ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong})
      for (int threads : {1, 2})
        for (bool steady : {false, true}) {
          if (scene == kCornellShadowed && mode != ShadingMode::kPhong) continue;  // the command line's default
          const std::string name = std::string(scene == kCornell   ? "cornell_1024x1024"
                                               : scene == kSphere ? "sphere1M_1920x1080"
                                                                  : "cornell_shadowed_512x512") +
                                   (steady ? "_steady" : "") + "/" + shading_mode_name(mode) + "/threads:" +
                                   std::to_string(threads);
          benchmark::RegisterBenchmark(name.c_str(), BM_Raster, static_cast<SceneId>(scene), mode, threads, steady)
              ->UseRealTime()
              ->Unit(benchmark::kMillisecond);
        }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
