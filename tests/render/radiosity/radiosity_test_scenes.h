#pragma once
// Small scenes built in code for the radiosity tests.

#include <string>
#include <utility>

#include "radiant/render/radiosity/elements.h"
#include "radiant/scene/scene.h"
#include "radiant/geometry/shapes.h"
#include "radiant/import/common/bake.h"
#include "radiant/import/common/emitters.h"

namespace radiant::test {

inline std::uint32_t add_material(Scene& s, Rgb rho) {
  Material m;
  m.name = "material ";  // built by append: GCC 12 warns falsely (-Wrestrict) on "m" + string
  m.name.append(std::to_string(s.materials.size()));
  m.bsdf = Lambert{rho};
  s.materials.push_back(std::move(m));
  return std::uint32_t(s.materials.size() - 1);
}

inline void add_mesh(Scene& s, TriangleMesh mesh, std::uint32_t material) {
  assign_material(mesh, material);
  s.meshes.push_back(std::move(mesh));
}

// Makes mesh `m` a one-sided emitter of exitance E (radiance E / pi).
inline void make_emitter(Scene& s, std::size_t m, Rgb exitance) {
  attach_area_light(s.meshes[m], int(m), {.radiance = exitance / kPi}, s.lights);
}

// The six faces of the cube [0, side]^3, each its own mesh, facing inwards.
inline Scene closed_cube(float side, Rgb rho) {
  Scene s;
  const auto mat = add_material(s, rho);
  const float h = side / 2;
  const Vec3 c{h, h, h};
  const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& a : axes) add_mesh(s, make_quad(c - a * h, {side, side}, a), mat);
  s.camera.position = c;
  s.camera.look_at = c + Vec3(0, 0, -1);
  return s;
}

// Sum of A_i F_ij over elements i of mesh a and j of mesh b, divided by the area of a: the
// patch-to-patch form factor. row(i, out) fills out[j] = F_ij for every element j.
template <class Row>
double mesh_form_factor(const radiosity::Elements& el, std::uint32_t a, std::uint32_t b, Row&& row) {
  double sum = 0, area = 0;
  std::vector<float> out(el.size());
  for (std::uint32_t i = 0; i < el.size(); ++i) {
    if (el.elements[i].mesh != a) continue;
    area += el.elements[i].area;
    row(i, out);
    double r = 0;
    for (std::uint32_t j = 0; j < el.size(); ++j)
      if (el.elements[j].mesh == b) r += out[j];
    sum += el.elements[i].area * r;
  }
  return sum / area;
}

// The inside of a unit sphere (an icosphere of `level`: 20 * 4^level triangles) of reflectance
// rho whose top tenth of the area (the triangles highest up, to within half of one) emits e:
// mesh 0 the cap, mesh 1 the rest.
inline Scene sphere_with_cap(float rho, Rgb e, int level = 2) {
  TriangleMesh sphere = make_ico_sphere({0, 0, 0}, 1, level);
  flip(sphere);
  std::vector<std::size_t> order(sphere.triangle_count());
  for (std::size_t f = 0; f < order.size(); ++f) order[f] = f;
  auto height = [&](std::size_t f) { return sphere.vertex(f, 0).y + sphere.vertex(f, 1).y + sphere.vertex(f, 2).y; };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return height(a) > height(b); });
  TriangleMesh cap, rest;
  for (TriangleMesh* m : {&cap, &rest}) m->positions = sphere.positions, m->normals = sphere.normals;
  const float total = sphere.area();
  float cap_area = 0;
  for (std::size_t f : order) {
    const float a = 0.5f * length(sphere.face_normal(f));
    const bool in_cap = cap_area + 0.5f * a < 0.1f * total;
    if (in_cap) cap_area += a;
    (in_cap ? cap : rest).triangles.push_back(sphere.triangles[f]);
  }
  Scene s;
  const auto mat = add_material(s, Rgb(rho));
  add_mesh(s, std::move(cap), mat);
  add_mesh(s, std::move(rest), mat);
  make_emitter(s, 0, e);
  return s;
}

}  // namespace radiant::test
