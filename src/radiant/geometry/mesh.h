#pragma once
// An indexed triangle mesh in world space, the one kind of geometry every renderer draws.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "radiant/color/rgb.h"
#include "radiant/math/vec.h"

namespace radiant {

struct TriangleMesh {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // per vertex, unit length; empty only before finalize()
  std::vector<Vec2> uvs;      // per vertex, or empty
  std::vector<Rgb> colors;    // per vertex (PLY, glTF COLOR_0, Mitsuba's vertex_color), or empty
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> face_material;  // per triangle, an index into Scene::materials
  int area_light = -1;  // index into Scene::lights when the mesh emits, else -1

  std::size_t triangle_count() const { return triangles.size(); }
  Vec3 vertex(std::size_t face, int corner) const { return positions[triangles[face][corner]]; }
  // Unnormalised geometric normal (p1 - p0) x (p2 - p0); its length is twice the area.
  Vec3 face_normal(std::size_t face) const;
  float area() const;
};

// Angle-weighted average of the normals of the faces that meet at each vertex
// (Thürmer & Wüthrich 1998): independent of how a polygon was split into triangles.
std::vector<Vec3> angle_weighted_normals(const std::vector<Vec3>& positions,
                                         const std::vector<std::array<std::uint32_t, 3>>& triangles);

// Keeps the triangles (and their materials) for which keep(mesh, face) is true, in order;
// returns how many it removed.
template <class Keep>
std::size_t keep_triangles_if(TriangleMesh& mesh, Keep keep) {
  std::size_t kept = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (!keep(mesh, f)) continue;
    mesh.triangles[kept] = mesh.triangles[f];
    if (!mesh.face_material.empty()) mesh.face_material[kept] = mesh.face_material[f];
    ++kept;
  }
  const std::size_t removed = mesh.triangles.size() - kept;
  mesh.triangles.resize(kept);
  if (!mesh.face_material.empty()) mesh.face_material.resize(kept);
  return removed;
}

// Removes triangles with repeated indices or zero area; returns how many it removed.
std::size_t remove_degenerate_triangles(TriangleMesh& mesh);

}  // namespace radiant
