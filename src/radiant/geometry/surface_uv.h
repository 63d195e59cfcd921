#pragma once
// Texture coordinates at a point of a triangle, and the width in uv of a footprint there:
// what every renderer needs to look textures up.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "radiant/geometry/mesh.h"

namespace radiant {

// The triangle's uv at barycentrics (u, v): the mesh's own, or pbrt's default (0,0), (1,0),
// (1,1) for a mesh without them.
inline Vec2 uv_at(const TriangleMesh& mesh, std::uint32_t face, float u, float v) {
  if (mesh.uvs.empty()) return {u + v, v};
  const auto& tri = mesh.triangles[face];
  return mesh.uvs[tri[0]] * (1 - u - v) + mesh.uvs[tri[1]] * u + mesh.uvs[tri[2]] * v;
}

// How the surface point moves with u and with v on one triangle (constant over it): the
// tangents normal and bump maps perturb the normal along. A triangle whose uvs are degenerate
// gets its first edge and the edge perpendicular to it in its plane.
struct UvTangents {
  Vec3 dpdu, dpdv;
};
inline UvTangents uv_tangents(const TriangleMesh& mesh, std::uint32_t face) {
  const auto& tri = mesh.triangles[face];
  const Vec3 p0 = mesh.positions[tri[0]], e1 = mesh.positions[tri[1]] - p0, e2 = mesh.positions[tri[2]] - p0;
  Vec2 d1{1, 0}, d2{1, 1};  // pbrt's default uvs, (0,0), (1,0), (1,1)
  if (!mesh.uvs.empty()) {
    d1 = mesh.uvs[tri[1]] - mesh.uvs[tri[0]];
    d2 = mesh.uvs[tri[2]] - mesh.uvs[tri[0]];
  }
  // e1 = dpdu d1.x + dpdv d1.y and e2 likewise: solve the 2x2 system.
  const float det = d1.x * d2.y - d1.y * d2.x;
  if (std::abs(det) > 1e-12f) {
    const float inv = 1 / det;
    return {(e1 * d2.y - e2 * d1.y) * inv, (e2 * d1.x - e1 * d2.x) * inv};
  }
  return {e1, cross(cross(e1, e2), e1)};
}

// The mesh's vertex colour interpolated at barycentrics (u, v); the mesh must have colours.
inline Rgb color_at(const TriangleMesh& mesh, std::uint32_t face, float u, float v) {
  const auto& tri = mesh.triangles[face];
  return mesh.colors[tri[0]] * (1 - u - v) + mesh.colors[tri[1]] * u + mesh.colors[tri[2]] * v;
}

// The footprint of a lookup in uv: the two axes of the parallelogram it covers (full widths).
// A point lookup has both zero.
// A coarse footprint (see coarse_uv_footprint_at) is isotropic and asks for the cheapest
// filter that covers it.
struct UvFootprint {
  Vec2 major{0, 0}, minor{0, 0};
  bool coarse = false;
  // Stochastic filtering (Pharr et al. 2024, "Filtering after shading with stochastic texture
  // filtering"): a number in [0, 1) that picks one of the filter's probes and one of its two
  // MIP levels, each with the weight the filter gives it, so that the lookup's expectation is
  // the filtered value at a fraction of its cost; the pixel's samples average the rest.
  // Negative: filter deterministically.
  float choice = -1;
  static UvFootprint isotropic(float width) { return {{width, 0}, {0, width}}; }
};

// The footprint for light that arrives averaged over a non-specular lobe, where texture detail
// is blurred anyway: isotropic, as wide as the cone's stretched width mapped by the triangle's
// mean uv scale (the square root of its uv area over its surface area). A fraction of the
// work of the exact axes below, and of the filtering.
inline UvFootprint coarse_uv_footprint_at(const TriangleMesh& mesh, std::uint32_t face, float world_width, Vec3 direction,
                                          Vec3 ng) {
  if (!(world_width > 0)) return {};
  const auto& tri = mesh.triangles[face];
  const Vec3 p0 = mesh.positions[tri[0]];
  const float surface = length(cross(mesh.positions[tri[1]] - p0, mesh.positions[tri[2]] - p0));
  float uv_area = 1;  // pbrt's default uvs: half the unit square, per half the triangle's
  if (!mesh.uvs.empty()) {
    const Vec2 a = mesh.uvs[tri[0]], d1 = mesh.uvs[tri[1]] - a, d2 = mesh.uvs[tri[2]] - a;
    uv_area = std::abs(d1.x * d2.y - d1.y * d2.x);
  }
  if (!(surface > 0)) return {};
  const float stretch = std::min(1000.0f, 1 / std::max(std::abs(dot(direction, ng)), 1e-3f));
  UvFootprint f = UvFootprint::isotropic(world_width * stretch * std::sqrt(uv_area / surface));
  f.coarse = true;
  return f;
}

// The footprint in uv of a ray cone `world_width` wide meeting the triangle along `direction`:
// across the view it is the cone's width; along the view's projection on the surface it is
// stretched by 1 / cos (capped at 1000). Both axes are mapped to uv by the triangle's own
// uv-to-surface map (pbrt's default uvs where the mesh has none). ng: the unit face normal.
inline UvFootprint uv_footprint_at(const TriangleMesh& mesh, std::uint32_t face, float world_width, Vec3 direction, Vec3 ng) {
  if (!(world_width > 0)) return {};
  const auto& tri = mesh.triangles[face];
  const Vec3 p0 = mesh.positions[tri[0]], e1 = mesh.positions[tri[1]] - p0, e2 = mesh.positions[tri[2]] - p0;
  Vec2 a{0, 0}, b{1, 0}, c{1, 1};
  if (!mesh.uvs.empty()) {
    a = mesh.uvs[tri[0]];
    b = mesh.uvs[tri[1]];
    c = mesh.uvs[tri[2]];
  }
  const Vec2 d1 = b - a, d2 = c - a;
  // A surface vector w = alpha e1 + beta e2 (least squares in the plane) moves uv by
  // alpha d1 + beta d2.
  const float g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2);
  const float det = g11 * g22 - g12 * g12;
  if (!(det > 0)) return {};
  const float inv_det = 1 / det;
  auto to_uv = [&](Vec3 w) {
    const float r1 = dot(w, e1), r2 = dot(w, e2);
    const float alpha = (g22 * r1 - g12 * r2) * inv_det, beta = (g11 * r2 - g12 * r1) * inv_det;
    return d1 * alpha + d2 * beta;
  };
  const float cosine = std::abs(dot(direction, ng));
  Vec3 along = direction - ng * dot(direction, ng);
  if (length_squared(along) < 1e-12f) along = std::abs(ng.x) < 0.9f ? cross(ng, Vec3(1, 0, 0)) : cross(ng, Vec3(0, 1, 0));
  along = normalize(along);
  const Vec3 across = cross(ng, along);  // unit: ng and along are unit and perpendicular
  const float stretch = std::min(1000.0f, 1 / std::max(cosine, 1e-3f));
  return {to_uv(along * (world_width * stretch)), to_uv(across * world_width)};
}

}  // namespace radiant
