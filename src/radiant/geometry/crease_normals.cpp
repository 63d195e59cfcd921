#include "radiant/geometry/crease_normals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "radiant/geometry/unit_direction.h"

namespace radiant {

namespace {

// Of unit-scaled edges, so that long edges (1e20) cannot overflow the products.
float angle_between(Vec3 a, Vec3 b) {
  a = unit_direction(a);
  b = unit_direction(b);
  return std::atan2(length(cross(a, b)), dot(a, b));
}

// Disjoint sets over the k corners around one vertex, joined smaller root under larger so
// that a fan's root is its first corner in face order. Reused from vertex to vertex.
struct CornerSets {
  std::vector<std::uint32_t> parent;

  void reset(std::uint32_t k) {
    parent.resize(k);
    for (std::uint32_t i = 0; i < k; ++i) parent[i] = i;
  }
  std::uint32_t root(std::uint32_t i) {
    std::uint32_t r = i;
    while (parent[r] != r) r = parent[r];
    while (parent[i] != r) i = std::exchange(parent[i], r);  // path compression
    return r;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = root(a);
    b = root(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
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
  for (std::size_t f = 0; f < face_count; ++f) face_normal[f] = unit_normal_or_z(mesh, f);
  // The corners around each vertex, as (face, corner) in face order (compressed rows).
  std::vector<std::uint32_t> start(mesh.positions.size() + 1, 0);
  for (const auto& t : mesh.triangles)
    for (std::uint32_t v : t) ++start[v + 1];
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) start[v + 1] += start[v];
  std::vector<std::pair<std::uint32_t, int>> corners(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t f = 0; f < face_count; ++f)
      for (int c = 0; c < 3; ++c) corners[fill[mesh.triangles[f][c]]++] = {static_cast<std::uint32_t>(f), c};
  }

  const float limit = crease_angle + 1e-5f;
  const bool never_split = crease_angle >= kPi;
  constexpr std::uint32_t kNone = ~std::uint32_t(0);
  // Per vertex, reused: the fans, the edges at the vertex, each fan's normal sum and new vertex.
  CornerSets fans;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // (other end, corner)
  std::vector<Vec3> sum;
  std::vector<std::uint32_t> new_vertex;
  std::vector<Vec3> positions, normals;
  std::vector<Vec2> uvs;
  std::vector<Rgb> colors;
  std::vector<std::array<std::uint32_t, 3>> triangles(face_count);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const std::pair<std::uint32_t, int>* around = corners.data() + start[v];
    const std::uint32_t k = start[v + 1] - start[v];
    // Corners whose faces share an edge here and meet at no more than the crease angle are
    // joined. Sorting the edges makes this O(k log k), where comparing every pair of the k
    // faces was O(k^2) (a fan of 30000 took 15 s).
    fans.reset(k);
    if (never_split) {
      for (std::uint32_t i = 1; i < k; ++i) fans.join(0, i);
    } else {
      edges.clear();
      for (std::uint32_t i = 0; i < k; ++i) {
        const auto [f, c] = around[i];
        edges.emplace_back(mesh.triangles[f][(c + 1) % 3], i);
        edges.emplace_back(mesh.triangles[f][(c + 2) % 3], i);
      }
      std::sort(edges.begin(), edges.end());
      // Each face on an edge is joined to the edge's first face (more than two only where the
      // mesh is not manifold) if they meet at no more than the angle.
      for (std::size_t first = 0, e = 1; e < edges.size(); ++e) {
        if (edges[e].first != edges[first].first) {
          first = e;
          continue;
        }
        const std::uint32_t a = around[edges[first].second].first, b = around[edges[e].second].first;
        if (angle_between(face_normal[a], face_normal[b]) <= limit) fans.join(edges[first].second, edges[e].second);
      }
    }
    // A fan's normal: its faces' normals weighted by their corner angles, summed in face order.
    sum.assign(k, Vec3(0, 0, 0));
    for (std::uint32_t i = 0; i < k; ++i) {
      const auto [f, c] = around[i];
      const Vec3 p = mesh.vertex(f, c);
      sum[fans.root(i)] += face_normal[f] * angle_between(mesh.vertex(f, (c + 1) % 3) - p, mesh.vertex(f, (c + 2) % 3) - p);
    }
    // One new vertex per fan.
    new_vertex.assign(k, kNone);
    for (std::uint32_t i = 0; i < k; ++i) {
      const std::uint32_t r = fans.root(i);
      if (new_vertex[r] == kNone) {
        new_vertex[r] = static_cast<std::uint32_t>(positions.size());
        const float len = length(sum[r]);
        positions.push_back(mesh.positions[v]);
        normals.push_back(len > 0 ? sum[r] / len : face_normal[around[r].first]);
        if (!mesh.uvs.empty()) uvs.push_back(mesh.uvs[v]);
        if (!mesh.colors.empty()) colors.push_back(mesh.colors[v]);
      }
      triangles[around[i].first][around[i].second] = new_vertex[r];
    }
  }
  mesh.positions = std::move(positions);
  mesh.normals = std::move(normals);
  mesh.uvs = std::move(uvs);
  mesh.colors = std::move(colors);
  mesh.triangles = std::move(triangles);
}

void apply_flat_normals(TriangleMesh& mesh) {
  TriangleMesh& m = mesh;
  std::vector<Vec3> positions, normals;
  std::vector<Vec2> uvs;
  std::vector<Rgb> colors;
  positions.reserve(3 * m.triangles.size());
  normals.reserve(3 * m.triangles.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const Vec3 n = unit_normal_or_z(m, f);
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t old = m.triangles[f][c];
      positions.push_back(m.positions[old]);
      normals.push_back(n);
      if (!m.uvs.empty()) uvs.push_back(m.uvs[old]);
      if (!m.colors.empty()) colors.push_back(m.colors[old]);
      m.triangles[f][c] = static_cast<std::uint32_t>(positions.size() - 1);
    }
  }
  m.positions = std::move(positions);
  m.normals = std::move(normals);
  m.uvs = std::move(uvs);
  m.colors = std::move(colors);
}

}  // namespace radiant
