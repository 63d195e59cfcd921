#include "radiant/render/radiosity/repeated_triangles.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <unordered_set>

namespace radiant::radiosity {
namespace {

// The corners' bits, rotated to start at the least (a rotation keeps the winding).
using Key = std::array<std::uint32_t, 9>;

Key key_of(Vec3 a, Vec3 b, Vec3 c) {
  std::array<std::array<std::uint32_t, 3>, 3> p;
  const Vec3 v[3] = {a, b, c};
  // +0.0f for -0.0f, so that equal positions have equal bits.
  for (int i = 0; i < 3; ++i)
    p[i] = {std::bit_cast<std::uint32_t>(v[i].x + 0.0f), std::bit_cast<std::uint32_t>(v[i].y + 0.0f),
            std::bit_cast<std::uint32_t>(v[i].z + 0.0f)};
  const int first = int(std::min_element(p.begin(), p.end()) - p.begin());
  Key k;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) k[std::size_t(3 * i + j)] = p[std::size_t((first + i) % 3)][std::size_t(j)];
  return k;
}

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (std::uint32_t w : k) h = (h ^ w) * 0x100000001b3ull;
    return std::size_t(h);
  }
};

}  // namespace

std::size_t drop_repeated_triangles(Scene& scene) {
  std::unordered_set<Key, KeyHash> seen;
  std::size_t dropped = 0;
  for (TriangleMesh& mesh : scene.meshes) {
    std::size_t kept = 0;
    for (std::size_t f = 0; f < mesh.triangle_count(); ++f) {
      if (!seen.insert(key_of(mesh.vertex(f, 0), mesh.vertex(f, 1), mesh.vertex(f, 2))).second) {
        ++dropped;
        continue;
      }
      mesh.triangles[kept] = mesh.triangles[f];
      if (!mesh.face_material.empty()) mesh.face_material[kept] = mesh.face_material[f];
      ++kept;
    }
    mesh.triangles.resize(kept);
    if (!mesh.face_material.empty()) mesh.face_material.resize(kept);
  }
  return dropped;
}

}  // namespace radiant::radiosity
