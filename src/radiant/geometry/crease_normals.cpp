#include "radiant/geometry/crease_normals.h"

#include <cmath>
#include <utility>

#include "radiant/geometry/unit_direction.h"

namespace radiant {

namespace {

// Of unit-scaled edges, so that long edges (1e20) cannot overflow the products.
float angle_between(Vec3 a, Vec3 b) {
  a = unit_direction(a);
  b = unit_direction(b);
  return std::atan2(length(cross(a, b)), dot(a, b));
}

// Rebuilds the vertex arrays from (old vertex, normal) pairs, one per triangle corner.
struct VertexSplitter {
  TriangleMesh& mesh;
  std::vector<Vec3> positions, normals;
  std::vector<Vec2> uvs;
  // Per old vertex, the new vertices made from it so far (normal, new index).
  std::vector<std::vector<std::pair<Vec3, std::uint32_t>>> made;

  explicit VertexSplitter(TriangleMesh& m) : mesh(m), made(m.positions.size()) {}

  std::uint32_t vertex(std::uint32_t old, Vec3 normal) {
    for (const auto& [n, index] : made[old])
      if (n.x == normal.x && n.y == normal.y && n.z == normal.z) return index;
    const auto index = static_cast<std::uint32_t>(positions.size());
    positions.push_back(mesh.positions[old]);
    normals.push_back(normal);
    if (!mesh.uvs.empty()) uvs.push_back(mesh.uvs[old]);
    made[old].emplace_back(normal, index);
    return index;
  }

  void finish() {
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    mesh.uvs = std::move(uvs);
  }
};

// The face's unit normal, or +z for a face without area (which gets no weight anyway).
Vec3 unit_normal_or_z(const TriangleMesh& m, std::size_t face) {
  const Vec3 n = unit_triangle_normal(m.vertex(face, 0), m.vertex(face, 1), m.vertex(face, 2));
  return n == Vec3(0, 0, 0) ? Vec3(0, 0, 1) : n;
}

}  // namespace

void apply_crease_normals(TriangleMesh& mesh, float crease_angle) {
  const std::size_t face_count = mesh.triangles.size();
  std::vector<Vec3> face_normal(face_count);
  std::vector<std::array<float, 3>> corner_angle(face_count);
  for (std::size_t f = 0; f < face_count; ++f) {
    face_normal[f] = unit_normal_or_z(mesh, f);
    for (int c = 0; c < 3; ++c) {
      const Vec3 p = mesh.vertex(f, c);
      corner_angle[f][c] = angle_between(mesh.vertex(f, (c + 1) % 3) - p, mesh.vertex(f, (c + 2) % 3) - p);
    }
  }
  // The corners around each vertex, as (face, corner) in face order (compressed rows).
  std::vector<std::uint32_t> start(mesh.positions.size() + 1, 0);
  for (const auto& t : mesh.triangles)
    for (std::uint32_t v : t) ++start[v + 1];
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) start[v + 1] += start[v];
  std::vector<std::pair<std::uint32_t, int>> corners(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < face_count; ++f)
    for (int c = 0; c < 3; ++c) corners[fill[mesh.triangles[f][c]]++] = {static_cast<std::uint32_t>(f), c};

  const float limit = crease_angle + 1e-5f;
  const bool never_split = crease_angle >= kPi;
  VertexSplitter splitter(mesh);
  std::vector<std::array<std::uint32_t, 3>> triangles(face_count);
  for (std::size_t f = 0; f < face_count; ++f) {
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh.triangles[f][c];
      Vec3 sum{0, 0, 0};
      // The same faces summed in the same order give the same bits, so corners on one side
      // of a crease share a vertex.
      for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
        const auto [g, cg] = corners[i];
        if (never_split || g == f || angle_between(face_normal[f], face_normal[g]) <= limit)
          sum += face_normal[g] * corner_angle[g][cg];
      }
      const float len = length(sum);
      triangles[f][c] = splitter.vertex(v, len > 0 ? sum / len : face_normal[f]);
    }
  }
  splitter.finish();
  mesh.triangles = std::move(triangles);
}

void apply_flat_normals(TriangleMesh& mesh) {
  TriangleMesh& m = mesh;
  std::vector<Vec3> positions, normals;
  std::vector<Vec2> uvs;
  positions.reserve(3 * m.triangles.size());
  normals.reserve(3 * m.triangles.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const Vec3 n = unit_normal_or_z(m, f);
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t old = m.triangles[f][c];
      positions.push_back(m.positions[old]);
      normals.push_back(n);
      if (!m.uvs.empty()) uvs.push_back(m.uvs[old]);
      m.triangles[f][c] = static_cast<std::uint32_t>(positions.size() - 1);
    }
  }
  m.positions = std::move(positions);
  m.normals = std::move(normals);
  m.uvs = std::move(uvs);
}

}  // namespace radiant
