#pragma once
// Checks of subdivided and tessellated meshes shared by the geometry and import tests:
// volume, closedness, outward unit normals, edges.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "radiant/geometry/mesh.h"
#include "radiant/geometry/polygon_mesh.h"
#include "radiant/geometry/subdivision.h"

namespace radiant::test {

inline SubdivisionOptions options(SubdivisionScheme scheme, int levels, bool limit = true) {
  SubdivisionOptions o;
  o.scheme = scheme;
  o.levels = levels;
  o.limit_positions = limit;
  return o;
}

constexpr auto kCatmark = SubdivisionScheme::catmull_clark;
constexpr auto kLoop = SubdivisionScheme::loop;

// Volume enclosed by a closed, outward-wound mesh (divergence theorem).
inline double volume(const TriangleMesh& m) {
  double v = 0;
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    v += double(dot(m.vertex(f, 0), cross(m.vertex(f, 1), m.vertex(f, 2)))) / 6;
  return v;
}

inline double angle(Vec3 a, Vec3 b) { return std::atan2(double(length(cross(a, b))), double(dot(a, b))); }

// Undirected edges of the triangles, by position (crease splits give one position two indices),
// each with the triangles on it.
inline std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges_of(const TriangleMesh& m) {
  const PolygonMesh welded = polygons_from_triangles(m);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  for (std::size_t f = 0; f < welded.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = welded.indices[3 * f + k], b = welded.indices[3 * f + (k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  return edges;
}

inline std::size_t distinct_positions(const TriangleMesh& m) { return polygons_from_triangles(m).positions.size(); }

// The largest angle between the normals of two triangles sharing an edge.
inline double max_dihedral_change(const TriangleMesh& m) {
  double worst = 0;
  for (const auto& [edge, faces] : edges_of(m))
    if (faces.size() == 2) worst = std::max(worst, angle(m.face_normal(faces[0]), m.face_normal(faces[1])));
  return worst;
}

// Every edge has exactly two triangles, and V - E + F = 2.
inline void expect_closed_sphere(const TriangleMesh& m) {
  const auto edges = edges_of(m);
  for (const auto& [edge, faces] : edges) ASSERT_EQ(faces.size(), 2u) << edge.first << "-" << edge.second;
  EXPECT_EQ(int(distinct_positions(m)) - int(edges.size()) + int(m.triangle_count()), 2);
}

// Every vertex normal is unit and on the front side of each triangle using it.
inline void expect_outward_unit_normals(const TriangleMesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const Vec3& n : m.normals) ASSERT_NEAR(length(n), 1, 1e-5f);
  for (std::size_t f = 0; f < m.triangle_count(); ++f)
    for (int c = 0; c < 3; ++c) ASSERT_GT(dot(m.face_normal(f), m.normals[m.triangles[f][c]]), 0) << "face " << f;
}

inline PolygonMesh grid(int n, float z) {  // n x n quads over [0, 1]^2 at height z, facing +z
  PolygonMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.push_back({float(i) / float(n), float(j) / float(n), z});
  const auto row = std::uint32_t(n + 1);
  for (std::uint32_t j = 0; j < std::uint32_t(n); ++j)
    for (std::uint32_t i = 0; i < std::uint32_t(n); ++i) {
      const std::uint32_t a = j * row + i;
      m.indices.insert(m.indices.end(), {a, a + 1, a + 1 + row, a + row});
      m.face_sizes.push_back(4);
    }
  return m;
}

inline bool has_position(const TriangleMesh& m, Vec3 p, float tol = 0) {
  return std::any_of(m.positions.begin(), m.positions.end(), [&](Vec3 q) { return length(q - p) <= tol; });
}

}  // namespace radiant::test
