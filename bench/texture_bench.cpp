// Textured path tracing: what image textures cost the ray tracer.
//
// PathTexturedImages: trace::render of the built-in "textures" scene at 400x225, path
// integrator, max depth 64, 16 spp, Owen-scrambled Sobol, tent filter, seed 0, with each of
// its checkerboards (the floor's colour, the wall's bump map, a sphere's colour and bump map,
// the fence's opacity mask) replaced by a 1024 x 1024 image of the same squares with noise
// added, so that every textured lookup goes through the MIP pyramid (trilinear, up to 8
// anisotropic probes). The box's scale of two checkerboards stays. 1 and 2 threads. The
// scene is built once, before any timing.
//
// PathTexturedImagesCached: the same with the pyramids built under a texture cache limit
// (image/texture_cache.h) of limit_mib MiB, so every lookup of a level larger than 64 x 64
// goes through the tile cache; the cache is emptied before each run, and "tile_reads" counts
// the tiles read from the backing file (the misses). The seven images take 7 x 16.8 MB.
//
// Reported: wall-clock time (UseRealTime); "Msamples/s" (kIsRate), and "Msamples/cpu-s", the
// same work per CPU-second of the whole process (the figure a busy neighbour disturbs least).
//
// Run: ./texture_bench --benchmark_filter='PathTexturedImages400x225/spp16/threads:1'

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <optional>
#include <utility>
#include <variant>

#include "radiant/image/mipmap.h"
#include "radiant/image/texture_cache.h"
#include "radiant/import/builtin_scenes.h"
#include "radiant/material/texture.h"
#include "radiant/math/rng.h"
#include "radiant/render/trace/trace_renderer.h"

namespace {

using namespace radiant;

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// A checkerboard as an image: one period (2 x 2 squares) over `side` texels, with a little
// value noise so that neighbouring texels and levels differ.
std::shared_ptr<const MipMap> checker_image(const CheckerTexture& c, int side) {
  Film f(side, side);
  Rng rng(7, std::uint64_t(side));
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const bool odd = ((2 * x / side) + (2 * y / side)) % 2 == 1;
      f.at(x, y) = (odd ? c.color1 : c.color0) * (0.9f + 0.2f * rng.next_float());
    }
  return std::make_shared<const MipMap>(f);
}

Scene load_image_textured() {
  std::optional<Scene> s = builtin_scene("textures");
  if (!s) {
    std::fprintf(stderr, "texture_bench: no built-in scene \"textures\"\n");
    std::exit(1);
  }
  for (Texture& t : s->textures)
    if (const auto* c = std::get_if<CheckerTexture>(&t)) {
      ImageTexture image;
      image.image = checker_image(*c, 1024);
      image.to_uv = c->to_uv;
      t = image;
    }
  return std::move(*s);
}

void render_textured(benchmark::State& state, const Scene& scene) {
  trace::TraceOptions o;
  o.width = 400;
  o.height = 225;
  o.spp = 16;
  o.seed = 0;
  o.filter = trace::FilterKind::kTent;
  o.sampler = trace::SamplerKind::kSobol;
  o.integrator.kind = trace::IntegratorKind::kPath;
  o.integrator.max_depth = 64;
  o.threads = int(state.range(0));
  o.progress = false;
  std::uint64_t samples = 0;
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    trace::TraceReport report;
    Film film = trace::render(scene, o, &report);
    benchmark::DoNotOptimize(film);
    samples += report.samples;
  }
  const double cpu = process_cpu_seconds() - cpu0;
  state.counters["Msamples/s"] = benchmark::Counter(double(samples) / 1e6, benchmark::Counter::kIsRate);
  state.counters["Msamples/cpu-s"] = double(samples) / 1e6 / cpu;
}

void BM_PathTexturedImages(benchmark::State& state) {
  static const Scene scene = load_image_textured();
  render_textured(state, scene);
}

void BM_PathTexturedImagesCached(benchmark::State& state) {
  TextureCacheSettings cache;
  cache.limit_bytes = std::uint64_t(state.range(1)) << 20;
  set_texture_cache(cache);
  static const Scene scene = load_image_textured();
  const std::uint64_t reads = texture_cache_stats().reads;
  render_textured(state, scene);
  state.counters["tile_reads"] = double(texture_cache_stats().reads - reads);
  set_texture_cache({});
}

}  // namespace

BENCHMARK(BM_PathTexturedImages)
    ->Name("PathTexturedImages400x225/spp16")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PathTexturedImagesCached)
    ->Name("PathTexturedImagesCached400x225/spp16")
    ->ArgNames({"threads", "limit_mib"})
    ->Args({1, 16})
    ->Args({2, 16})
    ->UseRealTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
