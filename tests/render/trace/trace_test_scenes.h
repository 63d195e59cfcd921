#pragma once
// Small scenes built in code for the ray tracer tests.

#include "radiant/scene/scene.h"
#include "radiant/geometry/shapes.h"
#include "radiant/import/common/emitters.h"

namespace radiant::test {

inline std::uint32_t add_material(Scene& s, Material m) {
  s.materials.push_back(std::move(m));
  return std::uint32_t(s.materials.size() - 1);
}

inline void add_mesh(Scene& s, TriangleMesh mesh, std::uint32_t material) {
  assign_material(mesh, material);
  s.meshes.push_back(std::move(mesh));
}

// Makes mesh `m` emit radiance L.
inline void make_emitter(Scene& s, std::size_t m, Rgb radiance, bool two_sided) {
  attach_area_light(s.meshes[m], int(m), {.radiance = radiance, .two_sided = two_sided}, s.lights);
}

inline Camera camera_at(Vec3 position, Vec3 look_at, float vfov_degrees) {
  Camera c;
  c.position = position;
  c.look_at = look_at;
  c.up = std::abs(normalize(look_at - position).y) > 0.99f ? Vec3(0, 0, 1) : Vec3(0, 1, 0);
  c.vfov = radians(vfov_degrees);
  c.near = 1e-3f;
  return c;
}

inline PointLight point_light(Vec3 position, Rgb intensity) {
  PointLight p;
  p.position = position;
  p.intensity = intensity;
  return p;
}

}  // namespace radiant::test
