#pragma once
// Clipping of triangles in homogeneous clip space, before the perspective divide
// (Sutherland-Hodgman), so that triangles crossing behind the camera stay correct.
//
// Each clipped vertex carries its barycentric weights with respect to the source triangle.
// Attributes are affine in clip space, so these weights are exact and every attribute can be
// interpolated later from the source triangle's own vertices.

#include <array>
#include <cstdint>

#include "radiant/math/vec.h"

namespace radiant::raster {

struct ClipVertex {
  Vec4 position;  // clip space
  Vec3 weights;   // barycentric weights of the source triangle's vertices
};

// A convex polygon: clipping a triangle by six planes leaves at most 3 + 6 vertices.
struct ClipPolygon {
  std::array<ClipVertex, 9> vertices;
  int count = 0;
};

// Guard band: x and y are clipped at |x| <= kGuardBand * w, outside the viewport, so the
// edges that x/y clipping creates never cross visible pixels, and screen coordinates stay
// small enough for fixed-point rasterization.
inline constexpr float kGuardBand = 2.0f;

// Bit mask of the clip planes a clip-space point lies outside of (0 = inside all): bit 0 near,
// 1 far (when clip_far), 2 to 5 the guard band's -x, +x, -y, +y. Inline and branch-free, as it
// runs three times per triangle; the same expressions as clip.cpp's plane distances.
inline std::uint32_t outcode(Vec4 p, bool clip_far) {
  const float band = kGuardBand * p.w;
  return std::uint32_t(p.z + p.w < 0) | (std::uint32_t(clip_far && p.w - p.z < 0) << 1) | (std::uint32_t(band + p.x < 0) << 2) |
         (std::uint32_t(band - p.x < 0) << 3) | (std::uint32_t(band + p.y < 0) << 4) | (std::uint32_t(band - p.y < 0) << 5);
}

// Clips a triangle to the view volume: near (z >= -w), far (z <= w, when clip_far),
// and the guard band in x and y. Returns the polygon, possibly empty.
ClipPolygon clip_triangle(const std::array<Vec4, 3>& triangle, bool clip_far);

}  // namespace radiant::raster
