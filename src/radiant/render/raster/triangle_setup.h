#pragma once
// Screen-space triangle setup for edge-function rasterization in fixed point.
//
// Vertices snap to 1/256 pixel (kSubpixelBits). Edge functions are evaluated exactly in
// 64-bit integers, so a pixel centre on an edge shared by two triangles is decided by the
// top-left rule alone: shared edges are covered exactly once, with no cracks.

#include <array>
#include <cstdint>

#include "radiant/math/vec.h"

namespace radiant::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelOne = 1 << kSubpixelBits;

inline constexpr std::int32_t kSourceWeights = -1;
inline constexpr std::int32_t kSwappedWeights = -2;

struct SetupTriangle {
  std::int32_t x[3], y[3];  // fixed-point screen positions, y down
  float inv_w[3];           // 1 / clip w of each vertex
  std::int8_t bias[3];      // 0 for top-left edges, -1 otherwise (fill rule)
  std::int32_t min_x, min_y, max_x, max_y;  // pixel bounding box, inclusive, on screen
  std::int64_t double_area;                 // > 0: vertices are ordered consistently
  std::uint32_t id;
  // Source-triangle weights of the three vertices, for clipped triangles: an index >= 0, or
  // kSourceWeights (the source's own vertices in order) or kSwappedWeights (the source's own,
  // with vertices 1 and 2 swapped: an unclipped triangle facing away).
  std::int32_t weights_index;
};

// Edge k is the edge opposite vertex k; its function is positive inside.
struct EdgeFunction {
  std::int64_t a, b, c;  // E(px, py) = a px + b py + c, px, py in fixed point
  std::int64_t at(std::int64_t px, std::int64_t py) const { return a * px + b * py + c; }
};

inline EdgeFunction edge_function(const SetupTriangle& t, int k) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;  // edge from vertex i to vertex j
  const std::int64_t a = -(std::int64_t(t.y[j]) - t.y[i]);
  const std::int64_t b = std::int64_t(t.x[j]) - t.x[i];
  return {a, b, -(a * t.x[i] + b * t.y[i])};
}

// Screen-space setup of a triangle given by clip-space positions (all w > 0). Returns false
// when it covers no pixel centre of a width x height image. When the vertices had to be
// reordered, `reordered` is set and vertices 1 and 2 were swapped.
bool setup_triangle(const std::array<Vec4, 3>& clip, int width, int height, SetupTriangle& out,
                    bool& reordered);

}  // namespace radiant::raster
