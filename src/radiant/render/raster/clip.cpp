#include "radiant/render/raster/clip.h"

namespace radiant::raster {
namespace {

constexpr int kPlaneCount = 6;

// Signed distance to plane i; inside where >= 0 (outcode()'s expressions, plane by plane).
float plane_distance(int plane, Vec4 p) {
  switch (plane) {
    case 0: return p.z + p.w;  // near
    case 1: return p.w - p.z;  // far
    case 2: return kGuardBand * p.w + p.x;
    case 3: return kGuardBand * p.w - p.x;
    case 4: return kGuardBand * p.w + p.y;
    default: return kGuardBand * p.w - p.y;
  }
}

// The point where edge (inside -> outside) meets the plane. Always computed from the inside
// vertex, so that the two triangles sharing an edge produce the very same vertex.
ClipVertex intersect(int plane, const ClipVertex& in, const ClipVertex& out) {
  const float d_in = plane_distance(plane, in.position);
  const float d_out = plane_distance(plane, out.position);
  const float t = d_in / (d_in - d_out);
  return {lerp(t, in.position, out.position), lerp(t, in.weights, out.weights)};
}

}  // namespace

ClipPolygon clip_triangle(const std::array<Vec4, 3>& triangle, bool clip_far) {
  ClipPolygon poly;
  poly.count = 3;
  poly.vertices[0] = {triangle[0], {1, 0, 0}};
  poly.vertices[1] = {triangle[1], {0, 1, 0}};
  poly.vertices[2] = {triangle[2], {0, 0, 1}};

  const std::uint32_t any_outside =
      outcode(triangle[0], clip_far) | outcode(triangle[1], clip_far) | outcode(triangle[2], clip_far);
  for (int plane = 0; plane < kPlaneCount && poly.count > 0; ++plane) {
    if (!(any_outside & (1u << plane))) continue;
    ClipPolygon next;
    for (int i = 0; i < poly.count; ++i) {
      const ClipVertex& a = poly.vertices[i];
      const ClipVertex& b = poly.vertices[(i + 1) % poly.count];
      const bool a_in = plane_distance(plane, a.position) >= 0;
      const bool b_in = plane_distance(plane, b.position) >= 0;
      if (a_in) next.vertices[next.count++] = a;
      if (a_in != b_in) next.vertices[next.count++] = a_in ? intersect(plane, a, b) : intersect(plane, b, a);
    }
    poly = next;
  }
  return poly;
}

}  // namespace radiant::raster
