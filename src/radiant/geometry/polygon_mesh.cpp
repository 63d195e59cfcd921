#include "radiant/geometry/polygon_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace radiant {

bool PolygonMesh::all_triangles() const {
  return std::all_of(face_sizes.begin(), face_sizes.end(), [](std::uint32_t n) { return n == 3; });
}

bool PolygonMesh::all_quads() const {
  return std::all_of(face_sizes.begin(), face_sizes.end(), [](std::uint32_t n) { return n == 4; });
}

PolygonMesh make_polygon_box(Vec3 lo, Vec3 hi) {
  PolygonMesh m;
  m.name = "box";
  // Vertex i has the x of hi when bit 0 is set, y with bit 1, z with bit 2.
  for (std::uint32_t i = 0; i < 8; ++i)
    m.positions.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  // Counter-clockwise seen from outside: +x, -x, +y, -y, +z, -z.
  m.indices = {1, 3, 7, 5,  0, 4, 6, 2,  2, 6, 7, 3,  0, 1, 5, 4,  4, 5, 7, 6,  0, 2, 3, 1};
  m.face_sizes.assign(6, 4);
  return m;
}

namespace {

// Cells of a uniform grid, `cell` wide, over the box from `lo`; a key packs 21 bits per axis.
struct WeldGrid {
  Vec3 lo;
  float cell;
  std::uint64_t key(int x, int y, int z) const {
    return (std::uint64_t(x) << 42) | (std::uint64_t(y) << 21) | std::uint64_t(z);
  }
  int coordinate(float v, float origin) const { return static_cast<int>((v - origin) / cell); }
};

}  // namespace

PolygonMesh weld_polygons(const PolygonMesh& mesh) {
  PolygonMesh out;
  out.name = mesh.name;
  out.creases = mesh.creases;
  if (mesh.positions.empty()) return out;
  Vec3 lo = mesh.positions.front(), hi = lo;
  for (const Vec3& p : mesh.positions) lo = min(lo, p), hi = max(hi, p);
  // 1e-5 of the size: far above the rounding of a tessellator's sin and cos (a seam computed
  // at 2 pi instead of 0), far below any spacing a cage meant to have.
  const float extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const float tolerance = extent > 0 ? 1e-5f * extent : 1;
  const WeldGrid grid{lo, tolerance};
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  std::vector<std::uint32_t> merged(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3 p = mesh.positions[v];
    const int cx = grid.coordinate(p.x, lo.x), cy = grid.coordinate(p.y, lo.y), cz = grid.coordinate(p.z, lo.z);
    // The first earlier vertex within the tolerance (in every axis) in this or a neighbouring cell.
    std::uint32_t found = std::numeric_limits<std::uint32_t>::max();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (cx + dx < 0 || cy + dy < 0 || cz + dz < 0) continue;
          const auto it = cells.find(grid.key(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (const std::uint32_t i : it->second) {
            const Vec3 d = out.positions[i] - p;
            if (std::abs(d.x) <= tolerance && std::abs(d.y) <= tolerance && std::abs(d.z) <= tolerance)
              found = std::min(found, i);
          }
        }
    if (found == std::numeric_limits<std::uint32_t>::max()) {
      found = static_cast<std::uint32_t>(out.positions.size());
      out.positions.push_back(p);
      cells[grid.key(cx, cy, cz)].push_back(found);
    }
    merged[v] = found;
  }
  for (EdgeCrease& c : out.creases) c.v0 = merged[c.v0], c.v1 = merged[c.v1];
  std::size_t first = 0;
  std::vector<std::uint32_t> face, sorted;
  for (const std::uint32_t n : mesh.face_sizes) {
    face.clear();
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t v = merged[mesh.indices[first + k]];
      if (face.empty() || face.back() != v) face.push_back(v);
    }
    first += n;
    while (face.size() > 1 && face.back() == face.front()) face.pop_back();
    // Merging can collapse a sliver (a pole's fan, a cone's apex) to an edge: drop it.
    sorted = face;
    std::sort(sorted.begin(), sorted.end());
    if (face.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
    out.indices.insert(out.indices.end(), face.begin(), face.end());
    out.face_sizes.push_back(static_cast<std::uint32_t>(face.size()));
  }
  return out;
}

PolygonMesh polygons_from_triangles(const TriangleMesh& mesh) {
  PolygonMesh faces;
  faces.name = mesh.name;
  faces.positions = mesh.positions;
  for (const auto& t : mesh.triangles) faces.indices.insert(faces.indices.end(), t.begin(), t.end());
  faces.face_sizes.assign(mesh.triangles.size(), 3);
  return weld_polygons(faces);
}

TriangleMesh triangulate(const PolygonMesh& mesh) {
  TriangleMesh out;
  out.name = mesh.name;
  out.positions = mesh.positions;
  std::size_t first = 0;
  for (const std::uint32_t n : mesh.face_sizes) {
    for (std::uint32_t k = 1; k + 1 < n; ++k)
      out.triangles.push_back({mesh.indices[first], mesh.indices[first + k], mesh.indices[first + k + 1]});
    first += n;
  }
  return out;
}

void check_polygon_mesh(const PolygonMesh& mesh) {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (mesh.face_sizes.empty()) fail("the mesh has no faces");
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (!is_finite(mesh.positions[v])) fail("vertex " + std::to_string(v) + " is not finite");
  std::size_t first = 0;
  for (std::size_t f = 0; f < mesh.face_sizes.size(); ++f) {
    const std::uint32_t n = mesh.face_sizes[f];
    const std::string face = "face " + std::to_string(f);
    if (n < 3) fail(face + " has " + std::to_string(n) + " corners (at least 3 needed)");
    if (first + n > mesh.indices.size()) fail(face + " runs past the end of the index list");
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t v = mesh.indices[first + k];
      if (v >= mesh.positions.size())
        fail(face + ": vertex index " + std::to_string(v) + " is out of range (" +
             std::to_string(mesh.positions.size()) + " vertices)");
      for (std::uint32_t j = 0; j < k; ++j)
        if (mesh.indices[first + j] == v) fail(face + " repeats vertex " + std::to_string(v));
    }
    first += n;
  }
  if (first != mesh.indices.size()) fail("the index list is longer than the faces need");
  for (std::size_t c = 0; c < mesh.creases.size(); ++c)
    if (!(mesh.creases[c].sharpness >= 0 && std::isfinite(mesh.creases[c].sharpness)))
      fail("crease " + std::to_string(c) + " has a sharpness that is negative or not finite");
}

}  // namespace radiant
