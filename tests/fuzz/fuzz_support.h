#pragma once
// What every fuzz target shares: an empty folder to resolve file names against, quiet
// warnings, and the invariants a scene that loaded without error must satisfy. A violated
// invariant aborts, so libFuzzer records the input like any crash: a loader that accepts
// input it cannot represent hands the renderers a scene that breaks them later.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <variant>

#include "radiant/scene/scene.h"
#include "radiant/scene/scene_error.h"

namespace radiant::fuzz {

// A folder that holds no files: file names in fuzzed scenes then fail to open, cleanly, instead
// of reading whatever the working directory holds.
inline const std::string& empty_folder() {
  static const std::string folder = [] {
    const auto path = std::filesystem::temp_directory_path() / "radiant-fuzz-empty";
    std::filesystem::create_directories(path);
    return path.string();
  }();
  return folder;
}

// Loader warnings (removed triangles, clamped colours) would flood the fuzzer's output and
// slow it down; a stream without a buffer drops what it is given.
inline void silence_warnings() { std::clog.rdbuf(nullptr); }

// With RADIANT_FUZZ_VERBOSE set, prints why an input was refused (to check that seeds load, or
// that a reproducer fails where it should): `RADIANT_FUZZ_VERBOSE=1 ./mesh_fuzzer input`.
inline void refused(const std::exception& e) {
  static const bool verbose = std::getenv("RADIANT_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "refused: %s\n", e.what());
}

inline void loaded(const Scene& scene) {
  static const bool verbose = std::getenv("RADIANT_FUZZ_VERBOSE") != nullptr;
  if (verbose)
    std::fprintf(stderr, "loaded: %zu meshes, %zu triangles, %zu materials, %zu lights\n", scene.meshes.size(),
                 scene.triangle_count(), scene.materials.size(), scene.lights.size());
}

[[noreturn]] inline void violated(const std::string& what) {
  std::fprintf(stderr, "scene invariant violated: %s\n", what.c_str());
  std::abort();
}

inline bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// What the renderers rely on without checking (docs/design.md): indices in range, one normal
// (unit) and material per vertex and face, finite numbers, lights that point back at their meshes.
inline void check_scene(const Scene& scene) {
  loaded(scene);
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const TriangleMesh& m = scene.meshes[i];
    const std::string name = "mesh " + std::to_string(i) + " '" + m.name + "'";
    if (m.normals.size() != m.positions.size()) violated(name + ": normals and positions differ in count");
    if (!m.uvs.empty() && m.uvs.size() != m.positions.size()) violated(name + ": uvs and positions differ in count");
    if (m.face_material.size() != m.triangles.size()) violated(name + ": face_material and triangles differ in count");
    for (const Vec3& p : m.positions)
      if (!finite(p)) violated(name + ": non-finite position");
    for (const Vec3& n : m.normals)
      if (!finite(n) || std::abs(length(n) - 1) > 1e-3f) violated(name + ": normal not of unit length");
    for (const Vec2& uv : m.uvs)
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) violated(name + ": non-finite uv");
    for (const auto& t : m.triangles)
      for (std::uint32_t v : t)
        if (v >= m.positions.size()) violated(name + ": vertex index out of range");
    for (std::uint32_t f : m.face_material)
      if (f >= scene.materials.size()) violated(name + ": material index out of range");
    if (m.area_light != -1) {
      if (m.area_light < 0 || std::size_t(m.area_light) >= scene.lights.size())
        violated(name + ": area light index out of range");
      const auto* light = std::get_if<AreaLight>(&scene.lights[std::size_t(m.area_light)]);
      if (light == nullptr || light->mesh != int(i)) violated(name + ": area light does not point back");
    }
  }
  auto unit = [](Vec3 v) { return finite(v) && std::abs(length(v) - 1) < 1e-3f; };
  for (const Light& l : scene.lights) {
    if (const auto* area = std::get_if<AreaLight>(&l))
      if (area->mesh < 0 || std::size_t(area->mesh) >= scene.meshes.size())
        violated("area light with a mesh index out of range");
    if (const auto* d = std::get_if<DistantLight>(&l); d && !unit(d->direction)) violated("distant light direction not unit");
    if (const auto* s = std::get_if<SpotLight>(&l); s && !unit(s->direction)) violated("spot light direction not unit");
    if (const auto* s = std::get_if<SkyLight>(&l); s && !unit(s->up)) violated("sky light up not unit");
  }
  const Camera& c = scene.camera;
  if (!finite(c.position) || !finite(c.look_at) || !finite(c.up)) violated("non-finite camera");
  try {
    const Transform view = c.world_to_camera();
    for (const auto& row : view.matrix().m)
      for (float x : row)
        if (!std::isfinite(x)) violated("camera matrix not finite");
  } catch (const std::invalid_argument& e) {
    violated(std::string("camera matrix refused: ") + e.what());
  }
  if (!(c.vfov > 0 && c.vfov < 3.1416f)) violated("camera field of view out of (0, pi)");
  if (!(c.near > 0 && c.far > c.near)) violated("camera near/far out of order");
  const RenderSettings& s = scene.settings;
  if (s.width < 1 || s.height < 1 || s.width > kMaxImageSide || s.height > kMaxImageSide)
    violated("image size out of range");
}

// One fuzz input for a loader of scene text (JSON, pbrt, Mitsuba): the bytes are the text,
// file names resolve against an empty folder, a SceneError is a clean refusal and a loaded
// scene must pass check_scene; any other exception escapes and is a finding.
template <class LoadText>
int run_text_loader(const std::uint8_t* data, std::size_t size, const char* source_name, LoadText load) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_scene(load(text, source_name, empty_folder()));
  } catch (const SceneError& e) {
    refused(e);
  }
  return 0;
}

}  // namespace radiant::fuzz
