#pragma once
// Which faces and vertices of each mesh a frame's visibility buffer shows. Flat and Gouraud
// shading light faces and vertices before the pixels are resolved; lighting only those the
// frame shows halves that work on a closed mesh (its far side is hidden) and more where
// things occlude each other.

#include <cstdint>
#include <span>
#include <vector>

#include "radiant/geometry/mesh.h"
#include "radiant/render/raster/visibility_buffer.h"

namespace radiant::raster {

struct SeenElements {
  // Per mesh, 1 where some pixel (or sample) shows the face or a face around the vertex.
  std::vector<std::vector<std::uint8_t>> faces, vertices;
};

// first_ids[m]: the id of mesh m's first triangle in `vis` (ascending). `seen` keeps its
// storage from frame to frame.
void find_seen_elements(const VisibilityBuffer& vis, std::span<const TriangleMesh> meshes,
                        std::span<const std::uint32_t> first_ids, SeenElements& seen);

}  // namespace radiant::raster
