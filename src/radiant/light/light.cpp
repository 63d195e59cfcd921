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
  for (Light& light : lights) {
    if (auto* d = std::get_if<DistantLight>(&light)) d->bounds = bounds;
    else if (auto* s = std::get_if<SkyLight>(&light)) s->bounds = bounds;
    else if (auto* e = std::get_if<EnvironmentLight>(&light)) e->bounds = bounds;
  }
}

}  // namespace radiant
