// Ray-tracer throughput: Embree queries through Radiant's EmbreeScene, Embree's raw rate on the
// same rays (the ceiling), and the path-traced Cornell box in samples per second.
//
// Scenes, each built once before any timing:
//   cornell  the built-in Cornell box (36 triangles).
//   bunny    the Cornell box with its two blocks replaced by the Stanford bunny
//            (tests/data/third_party/meshes/mitsuba-data/bunny.ply, 69,451 triangles) standing on the
//            floor, about 330 units tall: the same camera and the same light. Skipped (with an
//            error) when the test data is missing.
//
// Ray batches, precomputed outside the timed loop from the scene's camera at 512x512, one ray per
// pixel (jittered in the pixel) in scanline order, PCG32 with a fixed seed:
//   primary  camera rays over the whole image (262,144 rays; some leave through the open front);
//   shadow   from every primary hit that is not on the light, to a uniform random point on the
//            light (area-weighted triangle, uniform in it), offset with spawn_shadow_ray;
//   bounce   from every primary hit, cosine-distributed about the geometric normal facing the
//            camera, offset with spawn_ray.
// Each batch is traced by three loops over the same rays:
//   radiant  EmbreeScene::intersect (primary, bounce) / EmbreeScene::occluded (shadow);
//   raw      rtcIntersect1 / rtcOccluded1 on a scene built with the same flags (robust, low
//            quality: Embree's two-level build) from the same meshes, rays pre-converted to
//            RTCRay: the ceiling.
// Threads: 1 and 2 through tbb::task_arena, tbb::parallel_for over chunks of 1024 rays.
//
// Path tracing: trace::render of the built-in Cornell box at 512x512, path integrator, max depth
// 64, 16 spp, Owen-scrambled Sobol, tent filter, seed 0, 1 and 2 threads. The time includes
// the BVH build (negligible for 36 triangles) and the film; samples = 512 * 512 * 16 camera
// samples.
//
// Reported: wall-clock time (UseRealTime); "Mrays/s" or "Msamples/s" counters (kIsRate, divided
// by wall time); "Mrays/cpu-s" or "Msamples/cpu-s", the same work per CPU-second of the whole
// process (the rate per busy core: on a shared machine, the figure a neighbour's load disturbs
// least); "hit%" = fraction of the batch that hit (intersect) or was blocked (occluded).
//
// Run: ./trace_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <ctime>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "radiant/math/frame.h"
#include "radiant/math/rng.h"
#include "radiant/math/sampling.h"
#include "radiant/import/builtin_scenes.h"
#include "radiant/scene/camera_rays.h"
#include "radiant/import/mesh/mesh_file.h"
#include "radiant/geometry/shapes.h"
#include "radiant/render/trace/embree_scene.h"
#include "radiant/render/trace/surface.h"
#include "radiant/render/trace/trace_renderer.h"

#ifndef RADIANT_THIRD_PARTY_DATA
#define RADIANT_THIRD_PARTY_DATA "tests/data/third_party"
#endif

namespace {

using namespace radiant;

constexpr int kImage = 512;
constexpr std::size_t kChunk = 1024;

// CPU seconds used by the whole process, all threads: the machine is shared, so besides the
// wall-clock rate each benchmark reports its work per CPU-second ("per core"), which a busy
// neighbour inflates far less.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Embree's own scene over the same meshes, built like EmbreeScene's, for the raw rate.
class RawEmbree {
 public:
  explicit RawEmbree(const Scene& scene) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw std::runtime_error("cannot create an Embree device");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_LOW);
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
      const TriangleMesh& mesh = scene.meshes[m];
      if (mesh.triangles.empty()) continue;
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                            3 * sizeof(float), mesh.positions.size()));
      for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        v[3 * i] = mesh.positions[i].x;
        v[3 * i + 1] = mesh.positions[i].y;
        v[3 * i + 2] = mesh.positions[i].z;
      }
      auto* idx = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), mesh.triangles.size()));
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int c = 0; c < 3; ++c) idx[3 * t + c] = mesh.triangles[t][c];
      rtcCommitGeometry(g);
      rtcAttachGeometryByID(scene_, g, unsigned(m));
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene_);
  }
  ~RawEmbree() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  RawEmbree(const RawEmbree&) = delete;
  RawEmbree& operator=(const RawEmbree&) = delete;
  RTCScene scene() const { return scene_; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

RTCRay to_rtc(const Ray& ray) {
  RTCRay r;
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.dir_x = ray.direction.x;
  r.dir_y = ray.direction.y;
  r.dir_z = ray.direction.z;
  r.tnear = 0;
  r.tfar = ray.t_max;
  r.time = 0;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  return r;
}

enum class Batch { kPrimary, kShadow, kBounce };

struct Rays {
  std::vector<Ray> rays;
  std::vector<RTCRay> rtc;  // the same rays, converted once
};

struct BenchScene {
  Scene scene;
  std::unique_ptr<trace::EmbreeScene> accel;
  std::unique_ptr<RawEmbree> raw;
  Rays batches[3];
};

// Uniform points on the scene's emitting meshes, by area.
class LightSampler {
 public:
  explicit LightSampler(const Scene& scene) : scene_(scene) {
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
      const TriangleMesh& mesh = scene.meshes[m];
      if (mesh.area_light < 0) continue;
      for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        total_ += 0.5f * length(mesh.face_normal(f));
        tris_.push_back({m, f, total_});
      }
    }
    if (tris_.empty()) throw std::runtime_error("the scene has no emitting mesh");
  }
  Vec3 sample(float u_select, Vec2 u) const {
    const float target = u_select * total_;
    auto it = std::lower_bound(tris_.begin(), tris_.end(), target,
                               [](const Entry& e, float v) { return e.cdf < v; });
    if (it == tris_.end()) --it;
    const TriangleMesh& mesh = scene_.meshes[it->mesh];
    const Vec3 p0 = mesh.vertex(it->face, 0), p1 = mesh.vertex(it->face, 1), p2 = mesh.vertex(it->face, 2);
    const float su = std::sqrt(u.x);
    const float b1 = 1 - su, b2 = u.y * su;
    return p0 * (1 - b1 - b2) + p1 * b1 + p2 * b2;
  }

 private:
  struct Entry {
    std::size_t mesh, face;
    float cdf;
  };
  const Scene& scene_;
  std::vector<Entry> tris_;
  float total_ = 0;
};

void make_batches(BenchScene& b) {
  const Scene& scene = b.scene;
  const CameraRays camera(scene.camera, kImage, kImage);
  const LightSampler light(scene);
  Rng rng(0x5eed, 7);
  Rays& primary = b.batches[int(Batch::kPrimary)];
  Rays& shadow = b.batches[int(Batch::kShadow)];
  Rays& bounce = b.batches[int(Batch::kBounce)];
  for (int y = 0; y < kImage; ++y) {
    for (int x = 0; x < kImage; ++x) {
      const Vec2 j = rng.next_vec2();
      const Ray ray = camera.ray(float(x) + j.x, float(y) + j.y);
      primary.rays.push_back(ray);
      const std::optional<trace::Hit> hit = b.accel->intersect(ray);
      if (!hit) continue;
      const trace::SurfaceHit s = trace::surface_at(scene, *hit);
      const Vec3 n = dot(s.geometric_normal, ray.direction) < 0 ? s.geometric_normal : -s.geometric_normal;
      if (s.area_light < 0) {
        const Vec3 target = light.sample(rng.next_float(), rng.next_vec2());
        const Vec3 d = target - s.position;
        const float dist = length(d);
        shadow.rays.push_back(trace::spawn_shadow_ray(s.position, s.geometric_normal, d / dist, dist));
      }
      const Vec3 local = sample_cosine_hemisphere(rng.next_vec2());
      bounce.rays.push_back(trace::spawn_ray(s.position, s.geometric_normal, Frame::from_normal(n).to_world(local)));
    }
  }
  for (Rays& r : b.batches) {
    r.rtc.reserve(r.rays.size());
    for (const Ray& ray : r.rays) r.rtc.push_back(to_rtc(ray));
  }
}

Scene load_cornell() {
  std::optional<Scene> s = builtin_scene("cornell");
  if (!s) {
    std::fprintf(stderr, "trace_bench: no built-in scene \"cornell\"\n");
    std::exit(1);
  }
  return std::move(*s);
}

std::string bunny_path() { return std::string(RADIANT_THIRD_PARTY_DATA) + "/meshes/mitsuba-data/bunny.ply"; }

// The Cornell box with the bunny in place of the blocks; nullopt when the mesh is missing.
std::optional<Scene> load_bunny_scene() {
  if (!std::filesystem::exists(bunny_path())) return std::nullopt;
  Scene s = load_cornell();
  s.source = "bench:cornell-bunny";
  std::uint32_t white = 0;
  std::vector<TriangleMesh> kept;
  for (TriangleMesh& m : s.meshes) {
    if (m.name.find("block") != std::string::npos) {
      if (!m.face_material.empty()) white = m.face_material[0];
      continue;
    }
    kept.push_back(std::move(m));
  }
  s.meshes = std::move(kept);
  TriangleMesh bunny = load_mesh_file(bunny_path()).mesh;
  Vec3 lo(1e30f, 1e30f, 1e30f), hi(-1e30f, -1e30f, -1e30f);
  for (const Vec3& p : bunny.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const float scale = 330.0f / (hi.y - lo.y);
  const Vec3 centre = (lo + hi) * 0.5f;
  for (Vec3& p : bunny.positions)
    p = Vec3((p.x - centre.x) * scale + 278.0f, (p.y - lo.y) * scale, (p.z - centre.z) * scale + 280.0f);
  assign_material(bunny, white);
  bunny.area_light = -1;
  s.meshes.push_back(std::move(bunny));
  return s;
}

BenchScene* scene_named(const std::string& name) {
  static std::unique_ptr<BenchScene> cornell, bunny;
  static bool bunny_tried = false;
  auto build = [](Scene scene) {
    auto b = std::make_unique<BenchScene>();
    b->scene = std::move(scene);
    b->accel = std::make_unique<trace::EmbreeScene>(b->scene);
    b->raw = std::make_unique<RawEmbree>(b->scene);
    make_batches(*b);
    return b;
  };
  if (name == "cornell") {
    if (!cornell) cornell = build(load_cornell());
    return cornell.get();
  }
  if (!bunny_tried) {
    bunny_tried = true;
    if (std::optional<Scene> s = load_bunny_scene()) bunny = build(std::move(*s));
  }
  return bunny.get();
}

// Runs body(begin, end) -> count over the batch in chunks; returns the summed count.
template <typename Body>
std::size_t parallel_count(tbb::task_arena& arena, std::size_t n, const Body& body) {
  std::atomic<std::size_t> total{0};
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kChunk),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        total.fetch_add(body(r.begin(), r.end()), std::memory_order_relaxed);
                      },
                      tbb::simple_partitioner());
  });
  return total.load();
}

// How a batch is traced: Radiant's one-ray queries, its 16-ray packet queries (what the
// render loop uses for camera rays and first shadow rays), or Embree's rtcIntersect1 directly.
enum class Mode { kRadiant, kRadiantPacket, kEmbreeRaw };

void BM_Rays(benchmark::State& state, const std::string& scene_name, Batch batch, Mode mode) {
  const int threads = int(state.range(0));
  BenchScene* b = scene_named(scene_name);
  if (!b) {
    state.SkipWithError(("no bunny mesh at " + bunny_path()).c_str());
    return;
  }
  const Rays& rays = b->batches[int(batch)];
  const std::size_t n = rays.rays.size();
  const trace::EmbreeScene& accel = *b->accel;
  const RTCScene rtc_scene = b->raw->scene();
  const bool shadow = batch == Batch::kShadow;
  tbb::task_arena arena(threads);
  arena.initialize();
  std::size_t hits = 0;
  auto radiant_body = [&](std::size_t begin, std::size_t end) {
    std::size_t c = 0;
    if (shadow) {
      for (std::size_t i = begin; i < end; ++i) c += accel.occluded(rays.rays[i]);
    } else {
      for (std::size_t i = begin; i < end; ++i) c += accel.intersect(rays.rays[i]).has_value();
    }
    return c;
  };
  auto packet_body = [&](std::size_t begin, std::size_t end) {
    constexpr int kPacket = trace::EmbreeScene::kPacket;
    std::size_t c = 0;
    bool active[kPacket], blocked[kPacket];
    std::optional<trace::Hit> hit[kPacket];
    std::fill(active, active + kPacket, true);
    for (std::size_t i = begin; i < end; i += kPacket) {
      const int k = int(std::min<std::size_t>(kPacket, end - i));
      if (shadow) {
        accel.occluded(&rays.rays[i], active, k, blocked);
        c += std::size_t(std::count(blocked, blocked + k, true));
      } else {
        accel.intersect(&rays.rays[i], k, hit);
        c += std::size_t(std::count_if(hit, hit + k, [](const auto& h) { return h.has_value(); }));
      }
    }
    return c;
  };
  auto raw_body = [&](std::size_t begin, std::size_t end) {
    std::size_t c = 0;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    if (shadow) {
      for (std::size_t i = begin; i < end; ++i) {
        RTCRay r = rays.rtc[i];
        rtcOccluded1(rtc_scene, &context, &r);
        c += r.tfar < 0;
      }
    } else {
      for (std::size_t i = begin; i < end; ++i) {
        RTCRayHit rh;
        rh.ray = rays.rtc[i];
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(rtc_scene, &context, &rh);
        c += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
    }
    return c;
  };
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    hits = mode == Mode::kEmbreeRaw       ? parallel_count(arena, n, raw_body)
           : mode == Mode::kRadiantPacket ? parallel_count(arena, n, packet_body)
                                          : parallel_count(arena, n, radiant_body);
    benchmark::DoNotOptimize(hits);
  }
  const double cpu = process_cpu_seconds() - cpu0;
  state.counters["Mrays/cpu-s"] = double(n) * double(state.iterations()) / 1e6 / cpu;
  state.counters["Mrays/s"] =
      benchmark::Counter(double(n) * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
  state.counters["rays"] = double(n);
  state.counters["hit%"] = 100.0 * double(hits) / double(std::max<std::size_t>(n, 1));
}

void BM_PathCornell(benchmark::State& state) {
  static const Scene scene = load_cornell();
  trace::TraceOptions o;
  o.width = kImage;
  o.height = kImage;
  o.spp = int(state.range(1));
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
  state.counters["spp"] = double(o.spp);
}

void register_all() {
  const char* batch_names[] = {"primary", "shadow", "bounce"};
  for (const char* scene : {"cornell", "bunny"}) {
    for (int batch = 0; batch < 3; ++batch) {
      for (Mode mode : {Mode::kRadiant, Mode::kRadiantPacket, Mode::kEmbreeRaw}) {
        const char* mode_name = mode == Mode::kRadiant ? "radiant" : mode == Mode::kRadiantPacket ? "radiant_packet16" : "embree_raw";
        const std::string name = std::string("Rays/") + scene + "/" + batch_names[batch] + "/" + mode_name;
        benchmark::RegisterBenchmark(name.c_str(), BM_Rays, std::string(scene), Batch(batch), mode)
            ->ArgName("threads")
            ->Arg(1)
            ->Arg(2)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
  benchmark::RegisterBenchmark("PathCornell512/depth64", BM_PathCornell)
      ->ArgNames({"threads", "spp"})
      ->Args({1, 16})
      ->Args({2, 16})
      ->UseRealTime()
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
