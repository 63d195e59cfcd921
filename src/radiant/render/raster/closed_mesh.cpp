#include "radiant/render/raster/closed_mesh.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace radiant::raster {
namespace {

// Vertices welded by position: the index of the first vertex at each position, exactly
// (bit for bit, -0 as +0), or on a grid of 2^-20 of the mesh's extent (a uv sphere's seam
// repeats its first column at 2 pi, a few ulps away). Two vertices either side of a cell
// boundary stay apart: the mesh is then not called closed, which only forgoes what closure
// allows.
std::vector<std::uint32_t> welded(const TriangleMesh& mesh, Weld weld) {
  Vec3 lo = mesh.positions.front(), hi = lo;
  for (const Vec3& p : mesh.positions) lo = min(lo, p), hi = max(hi, p);
  const double cell = std::max(1e-30, double(std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z})) * 0x1p-20);
  auto key = [&](Vec3 p) -> std::array<std::uint32_t, 3> {
    if (weld == Weld::kExact) {
      std::array<std::uint32_t, 3> bits;
      const float c[3] = {p.x + 0.0f, p.y + 0.0f, p.z + 0.0f};
      std::memcpy(bits.data(), c, sizeof c);
      return bits;
    }
    const auto q = [&](float v, float o) { return std::uint32_t(std::llround((double(v) - double(o)) / cell)); };
    return {q(p.x, lo.x), q(p.y, lo.y), q(p.z, lo.z)};
  };
  struct Hash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& k) const {
      return (std::size_t(k[0]) * 0x9e3779b97f4a7c15ULL) ^ (std::size_t(k[1]) * 0xc2b2ae3d27d4eb4fULL) ^ k[2];
    }
  };
  std::unordered_map<std::array<std::uint32_t, 3>, std::uint32_t, Hash> first;
  first.reserve(mesh.positions.size());
  std::vector<std::uint32_t> out(mesh.positions.size());
  for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) out[v] = first.try_emplace(key(mesh.positions[v]), v).first->second;
  return out;
}

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t x) {  // with path halving
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

std::optional<std::vector<std::uint32_t>> closed_surface_parts(const TriangleMesh& mesh, Weld weld) {
  if (mesh.triangles.empty()) return std::nullopt;
  const std::vector<std::uint32_t> w = welded(mesh, weld);
  // Each directed edge once (with its triangle), and its reverse once: a closed, consistently
  // wound surface. A sorted array of (edge, triangle), filled and sorted in parallel: a hash
  // map of a 1M-triangle mesh's 3M edges took most of a second.
  const std::size_t n = mesh.triangles.size();
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges(3 * n);
  std::atomic<bool> degenerate{false};
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t f) {
    const auto& tri = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = w[tri[std::size_t(k)]], b = w[tri[std::size_t((k + 1) % 3)]];
      if (a == b) degenerate = true;  // a degenerate edge: not a clean surface
      edges[3 * f + std::size_t(k)] = {(std::uint64_t(a) << 32) | b, std::uint32_t(f)};
    }
  });
  if (degenerate) return std::nullopt;
  tbb::parallel_sort(edges.begin(), edges.end());
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].first == edges[i - 1].first) return std::nullopt;  // an edge run twice the same way
  // Parts are triangles joined across their paired edges (not at a shared vertex: a shell
  // touching another at one point is a part of its own).
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& [edge, f] : edges) {
    const std::uint64_t reverse = (edge << 32) | (edge >> 32);
    const auto twin = std::lower_bound(edges.begin(), edges.end(), std::pair{reverse, std::uint32_t(0)});
    if (twin == edges.end() || twin->first != reverse) return std::nullopt;
    parent[find(parent, f)] = find(parent, twin->second);
  }
  for (std::uint32_t f = 0; f < n; ++f) parent[f] = find(parent, f);
  return parent;
}

bool bounds_volumes_from_outside(const TriangleMesh& mesh) {
  const auto part = closed_surface_parts(mesh, Weld::kGrid);
  if (!part) return false;
  // Each part's signed volume, in double about a point of the mesh (far from the origin, float
  // products of absolute coordinates would be all rounding), clearly positive: a flat
  // two-sided sheet has none.
  const Vec3 o = mesh.positions[mesh.triangles[0][0]];
  std::unordered_map<std::uint32_t, std::pair<double, double>> volume;  // per part: 6 V, the sum of |terms|
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& tri = mesh.triangles[f];
    auto rel = [&](std::uint32_t v) {
      const Vec3 p = mesh.positions[v];
      return std::array<double, 3>{double(p.x) - o.x, double(p.y) - o.y, double(p.z) - o.z};
    };
    const auto a = rel(tri[0]), b = rel(tri[1]), c = rel(tri[2]);
    const double term = a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    auto& [v, magnitude] = volume[(*part)[f]];
    v += term;
    magnitude += std::abs(term);
  }
  return std::all_of(volume.begin(), volume.end(), [](const auto& entry) { return entry.second.first > 1e-9 * entry.second.second; });
}

}  // namespace radiant::raster
