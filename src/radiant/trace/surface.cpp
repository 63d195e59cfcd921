#include "radiant/trace/surface.h"

#include <algorithm>
#include <cmath>

namespace radiant::trace {
namespace {

float offset_scale(Vec3 p) {
  const float m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return (1 + m) * 0x1p-18f;  // ~32 float ulps of the largest coordinate
}

}  // namespace

SurfaceHit surface_at(const Scene& scene, const Hit& hit) {
  const TriangleMesh& mesh = scene.meshes[hit.mesh];
  const auto& tri = mesh.triangles[hit.face];
  const float w0 = 1 - hit.u - hit.v;
  SurfaceHit s;
  // Interpolating the vertices is more accurate than o + t d far from the origin.
  s.position = mesh.positions[tri[0]] * w0 + mesh.positions[tri[1]] * hit.u + mesh.positions[tri[2]] * hit.v;
  s.geometric_normal = normalize(mesh.face_normal(hit.face));
  const Vec3 n = mesh.normals[tri[0]] * w0 + mesh.normals[tri[1]] * hit.u + mesh.normals[tri[2]] * hit.v;
  const float len = length(n);
  s.shading_normal = len > 0 ? n / len : s.geometric_normal;
  s.material = &scene.materials[mesh.face_material[hit.face]];
  s.area_light = mesh.area_light;
  return s;
}

Ray spawn_ray(Vec3 p, Vec3 ng, Vec3 d, float t_max) {
  const Vec3 side = dot(ng, d) >= 0 ? ng : -ng;
  return {p + side * offset_scale(p), d, t_max};
}

Ray spawn_shadow_ray(Vec3 p, Vec3 ng, Vec3 d, float distance) {
  Ray r = spawn_ray(p, ng, d);
  if (std::isfinite(distance)) {
    const Vec3 target = p + d * distance;
    r.t_max = std::max(0.0f, distance * (1 - 1e-5f) - 2 * offset_scale(target));
  }
  return r;
}

}  // namespace radiant::trace
