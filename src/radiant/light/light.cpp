#include "radiant/light/light.h"

#include <algorithm>
#include <limits>

namespace radiant {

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

void fit_lights_to_scene(std::vector<Light>& lights, const SceneBounds& bounds) {
  // Every light that keeps the scene's bounds (those at infinity) is given them.
  for (Light& light : lights)
    switch_visit([&](auto& l) {
      if constexpr (requires { l.bounds = bounds; }) l.bounds = bounds;
    }, light);
}

}  // namespace radiant
