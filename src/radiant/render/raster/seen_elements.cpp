#include "radiant/render/raster/seen_elements.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>

namespace radiant::raster {
namespace {

// Rows run in parallel and neighbouring pixels share faces and vertices: a flag is read before
// it is set, so that a set flag's cache line stays shared instead of bouncing between cores.
void mark(std::vector<std::uint8_t>& flags, std::size_t i) {
  std::atomic_ref<std::uint8_t> flag(flags[i]);
  if (!flag.load(std::memory_order_relaxed)) flag.store(1, std::memory_order_relaxed);
}

}  // namespace

void find_seen_elements(const VisibilityBuffer& vis, std::span<const TriangleMesh> meshes,
                        std::span<const std::uint32_t> first_ids, SeenElements& seen) {
  seen.faces.resize(meshes.size());
  seen.vertices.resize(meshes.size());
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    seen.faces[m].assign(meshes[m].triangle_count(), 0);
    seen.vertices[m].assign(meshes[m].positions.size(), 0);
  }
  tbb::parallel_for(0, vis.height, [&](int y) {
    std::size_t m = 0;  // the mesh of the last pixel, tried first
    for (int x = 0; x < vis.width; ++x) {
      const std::uint32_t id = vis.primitive[vis.index(x, y)];
      if (id == kNoPrimitive) continue;
      const bool same = id >= first_ids[m] && (m + 1 == first_ids.size() || id < first_ids[m + 1]);
      if (!same) m = std::size_t(std::upper_bound(first_ids.begin(), first_ids.end(), id) - first_ids.begin()) - 1;
      const std::size_t face = id - first_ids[m];
      mark(seen.faces[m], face);
      for (const std::uint32_t v : meshes[m].triangles[face]) mark(seen.vertices[m], v);
    }
  });
}

}  // namespace radiant::raster
