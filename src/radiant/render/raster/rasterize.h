#pragma once
// Visibility: clip, set up, bin into tiles and scan-convert triangles with a depth test.
// Deterministic for any thread count: each tile draws its triangles in submission order,
// and on equal depth the first one drawn stays.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>
#include <span>

#include "radiant/render/raster/visibility_buffer.h"
#include "radiant/util/huge_page_allocator.h"

namespace radiant::raster {

struct FragmentMask;

// Triangles to draw, with vertices already in clip space. Triangle t of this mesh gets the
// id first_id + t in the visibility buffer. `mask` (fragment_mask.h), when given, discards
// the fragments where the mesh's opacity mask has holes.
struct ClipSpaceMesh {
  std::span<const Vec4> vertices;
  std::span<const std::array<std::uint32_t, 3>> triangles;
  std::uint32_t first_id = 0;
  const FragmentMask* mask = nullptr;
  // Skip the triangles that face away from the viewer (closed_mesh.h says when that changes
  // nothing).
  bool cull_back_faces = false;
};

struct RasterizeOptions {
  bool clip_far = true;       // false for an infinite far plane
  bool linear_depth = false;  // an orthographic projection (w = 1): depth from z_ndc
  // Depth alone (shadow maps): the buffer's primitive and weights are neither cleared nor
  // written, which saves four fifths of the memory traffic of a pass.
  bool depth_only = false;
};

VisibilityBuffer rasterize(std::span<const ClipSpaceMesh> meshes, int width, int height,
                           const RasterizeOptions& options = {});

// What rasterize() allocates, kept for the next frame: the visibility buffer, the triangle
// setups and the tile bins. Reusing them spares the page faults of fresh memory, which were a
// third of a 1M-triangle frame.
class RasterizeScratch {
 public:
  RasterizeScratch();
  ~RasterizeScratch();
  RasterizeScratch(const RasterizeScratch&) = delete;
  RasterizeScratch& operator=(const RasterizeScratch&) = delete;
  struct Storage;
  Storage& storage() { return *storage_; }

 private:
  std::unique_ptr<Storage> storage_;
};

// The same, into `scratch`; the buffer it returns lives there until the next call.
const VisibilityBuffer& rasterize(std::span<const ClipSpaceMesh> meshes, int width, int height,
                                  const RasterizeOptions& options, RasterizeScratch& scratch);

}  // namespace radiant::raster
