#include "radiant/import/common/bake.h"

#include <utility>

#include "radiant/geometry/unit_direction.h"

namespace radiant {

bool bake(TriangleMesh& mesh, const Transform& to_world) {
  bool finite = true;
  for (Vec3& p : mesh.positions) {
    p = to_world.point(p);
    finite = finite && is_finite(p);
  }
  for (Vec3& n : mesh.normals) n = unit_direction(to_world.normal(n));
  if (to_world.swaps_handedness())
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return finite;
}

void flip(TriangleMesh& mesh) {
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  for (Vec3& n : mesh.normals) n = -n;
}

}  // namespace radiant
