// libFuzzer target for the mesh-file path: load_mesh_memory (assimp's reader, then our
// degenerate and duplicate removal, crease normals and material reading), the MTL mapping
// and scene_around_mesh. Input layout, so that one target covers every format:
//   byte 0: bits 0-1 the format (obj, ply, stl, gltf), bit 2 flat normals,
//           bits 3-7 the crease angle in steps of 180/31 degrees;
//   the rest: the mesh file; for OBJ, text after a line "@@mtl" is the file fuzz.mtl, which
//   the OBJ names with "mtllib fuzz.mtl".
// Fuzzing assimp's parsers is not the goal (it has its own fuzzers); ours is what follows them.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.h"
#include "radiant/import/mesh/mesh_file.h"
#include "radiant/import/mesh/mesh_scene.h"
#include "radiant/scene/scene_error.h"
#include "radiant/geometry/subdivision.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  radiant::fuzz::silence_warnings();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static constexpr const char* kNames[] = {"fuzz.obj", "fuzz.ply", "fuzz.stl", "fuzz.gltf"};
  const unsigned selector = data[0];
  radiant::MeshFileOptions options;
  options.flat_normals = (selector >> 2) & 1u;
  options.crease_angle_degrees = float(selector >> 3) * (180.0f / 31.0f);
  options.keep_polygons = (size & 1u) != 0;  // the subdivision cage path, for odd-sized inputs

  const std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  std::vector<radiant::MemoryFile> files{{kNames[selector & 3u], rest}};
  if ((selector & 3u) == 0) {
    constexpr std::string_view kSeparator = "\n@@mtl\n";
    if (const auto at = rest.find(kSeparator); at != std::string_view::npos) {
      files[0].bytes = rest.substr(0, at);
      files.push_back({"fuzz.mtl", rest.substr(at + kSeparator.size())});
    }
  }
  try {
    radiant::LoadedMesh loaded = radiant::load_mesh_memory(files, options);
    if (options.keep_polygons) {
      // What "subdivide" does with a mesh file's cage: refused or subdivided, never a crash.
      try {
        radiant::SubdivisionOptions sub;
        sub.levels = 1;
        if (radiant::subdivided_face_count(loaded.cage, sub.scheme, sub.levels) < 100000)
        {
          const radiant::TriangleMesh m = radiant::subdivide(loaded.cage, sub);
          for (const auto& t : m.triangles)
            for (std::uint32_t v : t)
              if (v >= m.positions.size()) radiant::fuzz::violated("subdivided cage: vertex index out of range");
          for (const radiant::Vec3& p : m.positions)
            if (!radiant::fuzz::finite(p)) radiant::fuzz::violated("subdivided cage: non-finite position");
        }
      } catch (const std::invalid_argument&) {
      }
    }
    radiant::ImportReport report;
    const radiant::Scene scene = radiant::scene_around_mesh(std::move(loaded), "fuzz", report);
    radiant::fuzz::check_scene(scene);
  } catch (const radiant::SceneError& e) {
    radiant::fuzz::refused(e);
  }
  return 0;
}
