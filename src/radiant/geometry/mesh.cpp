#include "radiant/geometry/mesh.h"

#include <algorithm>
#include <cmath>

namespace radiant {

Vec3 TriangleMesh::face_normal(std::size_t face) const {
  const Vec3 p0 = vertex(face, 0);
  return cross(vertex(face, 1) - p0, vertex(face, 2) - p0);
}

float TriangleMesh::area() const {
  double sum = 0;
  for (std::size_t f = 0; f < triangles.size(); ++f) sum += 0.5 * length(face_normal(f));
  return static_cast<float>(sum);
}

namespace {
float angle_between(Vec3 a, Vec3 b) {
  // atan2 of |a x b| and a.b is accurate for all angles, unlike acos.
  return std::atan2(length(cross(a, b)), dot(a, b));
}
}  // namespace

std::vector<Vec3> angle_weighted_normals(const std::vector<Vec3>& positions,
                                         const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::vector<Vec3> normals(positions.size(), Vec3(0, 0, 0));
  for (const auto& tri : triangles) {
    const Vec3 p[3] = {positions[tri[0]], positions[tri[1]], positions[tri[2]]};
    const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
    const float len = length(n);
    if (len == 0) continue;
    for (int c = 0; c < 3; ++c) {
      const float angle = angle_between(p[(c + 1) % 3] - p[c], p[(c + 2) % 3] - p[c]);
      normals[tri[c]] += n * (angle / len);
    }
  }
  for (Vec3& n : normals) {
    const float len = length(n);
    n = len > 0 ? n / len : Vec3(0, 0, 1);  // isolated vertices get an arbitrary unit normal
  }
  return normals;
}

std::size_t remove_degenerate_triangles(TriangleMesh& mesh) {
  return keep_triangles_if(mesh, [](const TriangleMesh& m, std::size_t f) {
    const auto& t = m.triangles[f];
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    return !repeated && length_squared(m.face_normal(f)) != 0;
  });
}

}  // namespace radiant
