#include "radiant/render/raster/closed_mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace radiant::raster {
namespace {

// Vertices welded by position, on a grid of 2^-20 of the mesh's extent: the index of the first
// vertex in each cell. A uv sphere's seam repeats its first column at 2 pi, a few ulps away.
// Two vertices either side of a cell boundary stay apart: the mesh is then not called closed,
// which only forgoes culling.
std::vector<std::uint32_t> welded(const TriangleMesh& mesh) {
  Vec3 lo = mesh.positions.front(), hi = lo;
  for (const Vec3& p : mesh.positions) lo = min(lo, p), hi = max(hi, p);
  const double cell = std::max(1e-30, double(std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z})) * 0x1p-20);
  auto key = [&](Vec3 p) {
    const auto q = [&](float v, float o) { return std::uint64_t(std::llround((double(v) - double(o)) / cell)) & 0x1fffff; };
    return (q(p.x, lo.x) << 42) | (q(p.y, lo.y) << 21) | q(p.z, lo.z);
  };
  std::unordered_map<std::uint64_t, std::uint32_t> first;
  first.reserve(mesh.positions.size());
  std::vector<std::uint32_t> out(mesh.positions.size());
  for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) out[v] = first.try_emplace(key(mesh.positions[v]), v).first->second;
  return out;
}

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

bool bounds_volumes_from_outside(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  const std::vector<std::uint32_t> w = welded(mesh);
  // Each directed edge once, and its reverse once: a closed, consistently wound surface.
  std::unordered_map<std::uint64_t, std::uint32_t> directed;
  directed.reserve(mesh.triangles.size() * 3);
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = w[tri[std::size_t(k)]], b = w[tri[std::size_t((k + 1) % 3)]];
      if (a == b) return false;  // a degenerate edge: not a clean surface
      if (++directed[(std::uint64_t(a) << 32) | b] > 1) return false;
    }
  for (const auto& [edge, count] : directed)
    if (!directed.contains((edge << 32) | (edge >> 32))) return false;
  // Connected parts (by shared welded vertices), each of positive signed volume.
  std::vector<std::uint32_t> parent(mesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& tri : mesh.triangles)
    for (int k = 1; k < 3; ++k) parent[find(parent, w[tri[0]])] = find(parent, w[tri[std::size_t(k)]]);
  std::unordered_map<std::uint32_t, double> volume;  // six times each part's signed volume
  for (const auto& tri : mesh.triangles) {
    const Vec3 a = mesh.positions[tri[0]], b = mesh.positions[tri[1]], c = mesh.positions[tri[2]];
    volume[find(parent, w[tri[0]])] += double(dot(a, cross(b, c)));
  }
  return std::all_of(volume.begin(), volume.end(), [](const auto& v) { return v.second > 0; });
}

}  // namespace radiant::raster
