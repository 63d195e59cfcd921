#pragma once
// What a ray tracer needs to know about the point a ray hit, and how rays leave it.
// Inline: they run at every path vertex.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>

#include "radiant/geometry/surface_uv.h"
#include "radiant/material/material_choice.h"
#include "radiant/material/surface_detail.h"
#include "radiant/math/rng.h"
#include "radiant/material/textured_bsdf.h"
#include "radiant/render/trace/ray.h"
#include "radiant/scene/scene.h"

namespace radiant::trace {

struct SurfaceHit {
  Vec3 position;
  Vec3 geometric_normal;  // unit, from the triangle's winding
  Vec3 shading_normal;    // unit, interpolated from the vertex normals, bent by normal and bump maps
  const Material* material = nullptr;
  Bsdf bsdf;            // the material's, with its textures looked up here
  int area_light = -1;  // index into Scene::lights when the surface emits
  Vec2 uv{0, 0};        // set where textures, maps or a textured emitter need it
  Vec3 tangent{0, 0, 0};  // dpdu, for anisotropic BSDFs only (zero: any frame will do)
};

// The part a composite material shows at the hit: one per hit, by a hash of the hit (so a
// render is the same every time), salted apart from the texture filter's choice. Out of line:
// composites are rare, and surface_at stays small enough to inline.
[[gnu::noinline]] inline const Material& composite_part(const Scene& scene, const TriangleMesh& mesh, const Hit& hit,
                                                        const Material& composite, Vec3 ng, Vec3 direction) {
  const std::uint64_t key = mix_bits((std::uint64_t(std::bit_cast<std::uint32_t>(hit.u)) << 32 |
                                      std::bit_cast<std::uint32_t>(hit.v)) ^ 0x9e3779b97f4a7c15ull) ^ hit.face;
  const float u = float(mix_bits(key) >> 40) * 0x1p-24f;
  return choose_material(scene.materials, scene.textures, composite, dot(ng, direction) > 0,
                         uv_at(mesh, hit.face, hit.u, hit.v), UvFootprint{}, u);
}

// `cone_width`: the width of the ray's footprint at the hit (the pixel's cone), for filtering
// textures; 0 looks them up at the point. `coarse`: the ray carries light averaged over a
// non-specular lobe, which blurs any texture detail, so lookups take a coarse isotropic
// footprint (surface_uv.h) and the cheapest filter that covers it (a fraction of the cost).
// `stochastic`: the other lookups pick one probe of their filter (surface_uv.h), by a hash
// of the hit, so that a render is the same every time.
inline SurfaceHit surface_at(const Scene& scene, const Hit& hit, float cone_width = 0, Vec3 direction = {0, 0, 0},
                             bool coarse = false, bool stochastic = false) {
  const TriangleMesh& mesh = scene.meshes[hit.mesh];
  const auto& tri = mesh.triangles[hit.face];
  const float w0 = 1 - hit.u - hit.v;
  SurfaceHit s;
  // Interpolating the vertices is more accurate than o + t d far from the origin.
  s.position = mesh.positions[tri[0]] * w0 + mesh.positions[tri[1]] * hit.u + mesh.positions[tri[2]] * hit.v;
  s.geometric_normal = normalize(hit.ng);  // Embree's: the same as mesh.face_normal(hit.face)
  const Vec3 n = mesh.normals[tri[0]] * w0 + mesh.normals[tri[1]] * hit.u + mesh.normals[tri[2]] * hit.v;
  const float len = length(n);
  s.shading_normal = len > 0 ? n * (1 / len) : s.geometric_normal;
  s.material = &scene.materials[mesh.face_material[hit.face]];
  const Material& face_material = *s.material;
  if (s.material->composite()) [[unlikely]]
    s.material = &composite_part(scene, mesh, hit, *s.material, s.geometric_normal, direction);
  s.area_light = mesh.area_light;
  const Material& m = *s.material;
  // A composite's own normal or bump map (a Mitsuba normalmap around a blendbsdf) bends
  // whichever part shows; else the part's.
  const Material& detail = face_material.maps.any_detail() ? face_material : m;
  if (mesh.area_light >= 0) s.uv = uv_at(mesh, hit.face, hit.u, hit.v);
  if (!is_textured(m) && !detail.maps.any_detail()) {
    s.bsdf = m.bsdf;
    if (is_anisotropic(s.bsdf)) s.tangent = uv_tangents(mesh, hit.face).dpdu;
    return s;
  }
  const Vec2 uv = s.uv = uv_at(mesh, hit.face, hit.u, hit.v);
  UvFootprint footprint = coarse ? coarse_uv_footprint_at(mesh, hit.face, cone_width, direction, s.geometric_normal)
                                 : uv_footprint_at(mesh, hit.face, cone_width, direction, s.geometric_normal);
  if (stochastic && !coarse) {
    const std::uint64_t key = mix_bits(std::uint64_t(std::bit_cast<std::uint32_t>(hit.u)) << 32 |
                                       std::bit_cast<std::uint32_t>(hit.v)) ^ hit.face;
    footprint.choice = float(mix_bits(key) >> 40) * 0x1p-24f;
  }
  Rgb colour;
  const bool coloured = m.maps.vertex_colors && !mesh.colors.empty();
  if (coloured) colour = color_at(mesh, hit.face, hit.u, hit.v);
  s.bsdf = is_textured(m) ? bsdf_at(m, scene.textures, uv, footprint, coloured ? &colour : nullptr) : m.bsdf;
  if (is_anisotropic(s.bsdf)) s.tangent = uv_tangents(mesh, hit.face).dpdu;
  if (detail.maps.any_detail()) {
    const Vec3 ns = detail_normal(detail, scene.textures, uv, footprint, s.shading_normal, uv_tangents(mesh, hit.face));
    // Made safe for the viewer (a zero direction: none known).
    s.shading_normal = direction == Vec3(0, 0, 0) ? ns : keep_reflection_above(ns, s.geometric_normal, -direction);
  }
  return s;
}

// How far a ray's origin is pushed off a surface at p: ~32 float ulps of its largest coordinate.
inline float spawn_offset(Vec3 p) {
  const float m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return (1 + m) * 0x1p-18f;
}

// A ray leaving `p` in direction `d`, its origin pushed off the surface along the geometric
// normal (to the side d goes) by a distance that scales with the coordinates' magnitude, so
// that it does not hit the surface it leaves ("shadow acne").
inline Ray spawn_ray(Vec3 p, Vec3 ng, Vec3 d, float t_max = std::numeric_limits<float>::infinity()) {
  const Vec3 side = dot(ng, d) >= 0 ? ng : -ng;
  return {p + side * spawn_offset(p), d, t_max};
}

// A shadow ray from p towards a point at distance `distance` along unit direction d (stopping
// just short of it) or towards infinity.
inline Ray spawn_shadow_ray(Vec3 p, Vec3 ng, Vec3 d, float distance) {
  Ray r = spawn_ray(p, ng, d);
  if (std::isfinite(distance)) {
    const Vec3 target = p + d * distance;
    r.t_max = std::max(0.0f, distance * (1 - 1e-5f) - 2 * spawn_offset(target));
  }
  return r;
}

}  // namespace radiant::trace
