#include "radiant/geometry/scene_bounds.h"

#include <algorithm>
#include <limits>

namespace radiant {

// The centre of the axis-aligned box and the distance to its corner: not the smallest sphere,
// but one that bounds every vertex and is cheap and deterministic.
SceneBounds bounds_of(const std::vector<TriangleMesh>& meshes) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  Vec3 lo(kInf, kInf, kInf), hi(-kInf, -kInf, -kInf);
  for (const TriangleMesh& m : meshes)
    for (const Vec3& p : m.positions) {
      lo = min(lo, p);
      hi = max(hi, p);
    }
  if (!(lo.x <= hi.x)) return {};
  const Vec3 center = (lo + hi) * 0.5f;
  return {center, std::max(length(hi - center), 1e-6f)};
}

}  // namespace radiant
