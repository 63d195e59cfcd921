// Vertex normals for meshes that come without them (apply_crease_normals), and loading such a
// mesh from OBJ text, next to assimp's own smooth normals (its peer: aiProcess_GenSmoothNormals
// with the same 60 degree limit) on the same text.
//
// Meshes, built once before any timing:
//   fan     1,000,000 triangles around one vertex (a flat disk): the case that was quadratic.
//   sphere  a uv sphere of 1000 segments x 501 rings = 1,000,000 triangles: an ordinary mesh.
// Reported: wall-clock time per call (ms) and triangles per second. assimp runs on the sphere
// only: on the fan its smooth normals had not finished after 12 minutes.
//
// Run: ./mesh_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "radiant/geometry/crease_normals.h"
#include "radiant/geometry/shapes.h"
#include "radiant/import/mesh/mesh_file.h"

namespace {

using namespace radiant;

TriangleMesh fan_mesh() {
  constexpr std::uint32_t n = 1'000'000;
  TriangleMesh m;
  m.positions.push_back({0, 0, 0});
  for (std::uint32_t i = 0; i < n; ++i) {
    const double phi = 2 * 3.14159265358979323846 * i / n;
    m.positions.push_back({static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)), 0});
  }
  for (std::uint32_t i = 0; i < n; ++i) m.triangles.push_back({0, 1 + i, 1 + (i + 1) % n});
  return m;
}

TriangleMesh sphere_mesh() {
  TriangleMesh m = make_uv_sphere({0, 0, 0}, 1, 1000, 501);
  m.normals.clear();
  return m;
}

const TriangleMesh& mesh(int which) {
  static const TriangleMesh fan = fan_mesh(), sphere = sphere_mesh();
  return which == 0 ? fan : sphere;
}

// The mesh as OBJ text with positions and faces only.
const std::string& obj_text(int which) {
  static std::string text[2];
  if (text[which].empty()) {
    const TriangleMesh& m = mesh(which);
    char line[96];
    for (Vec3 p : m.positions) {
      std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
      text[which] += line;
    }
    for (const auto& t : m.triangles) {
      std::snprintf(line, sizeof line, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
      text[which] += line;
    }
  }
  return text[which];
}

void set_label(benchmark::State& state, int which) {
  state.SetLabel(which == 0 ? "fan" : "sphere");
  state.counters["tri/s"] = benchmark::Counter(static_cast<double>(state.iterations() * mesh(which).triangles.size()),
                                               benchmark::Counter::kIsRate);
}

void BM_CreaseNormals(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    TriangleMesh m = mesh(which);
    state.ResumeTiming();
    apply_crease_normals(m, radians(60));
    benchmark::DoNotOptimize(m.normals.data());
  }
  set_label(state, which);
}

void BM_LoadObjRadiant(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const MemoryFile file{"mesh.obj", obj_text(which)};
  for (auto _ : state) {
    LoadedMesh loaded = load_mesh_memory({&file, 1});
    benchmark::DoNotOptimize(loaded.mesh.normals.data());
  }
  set_label(state, which);
}

void BM_LoadObjAssimpSmoothNormals(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const std::string& text = obj_text(which);
  for (auto _ : state) {
    Assimp::Importer importer;
    importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 60.0f);
    const aiScene* scene = importer.ReadFileFromMemory(
        text.data(), text.size(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals, "obj");
    if (scene == nullptr || scene->mNumMeshes == 0) {
      state.SkipWithError("assimp could not read the OBJ text");
      return;
    }
    benchmark::DoNotOptimize(scene->mMeshes[0]->mNormals);
  }
  set_label(state, which);
}

BENCHMARK(BM_CreaseNormals)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LoadObjRadiant)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
// Not on the fan: assimp's smooth normals had not finished it after 12 minutes (2026-12-18).
BENCHMARK(BM_LoadObjAssimpSmoothNormals)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
