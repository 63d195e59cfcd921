#include "radiant/import/common/emitters.h"

#include <cmath>
#include <stdexcept>

namespace radiant {

std::optional<EmitterSphere> exact_sphere(const TriangleMesh& m, Vec3 center) {
  if (m.positions.empty()) return std::nullopt;
  const float radius = length(m.positions.front() - center);
  if (!(radius > 0)) return std::nullopt;
  for (const Vec3& p : m.positions)
    if (std::abs(length(p - center) - radius) > 1e-4f * radius) return std::nullopt;
  if (!m.normals.empty() && dot(m.normals.front(), m.positions.front() - center) <= 0) return std::nullopt;
  return EmitterSphere{center, radius};
}

bool attach_area_light(TriangleMesh& mesh, int mesh_index, const Emission& emission, std::vector<Light>& lights) {
  if (emission.radiance.is_black() || (emission.texture && texture_mean(*emission.texture).is_black())) return false;
  AreaLight light;
  light.mesh = mesh_index;
  light.radiance = emission.radiance;
  light.two_sided = emission.two_sided;
  light.texture = emission.texture;
  light.measure(mesh);
  if (!(light.area > 0)) throw std::invalid_argument("the emitting shape has no area");
  if (emission.sphere) light.use_sphere_sampling(emission.sphere->center, emission.sphere->radius);
  mesh.area_light = static_cast<int>(lights.size());
  lights.emplace_back(std::move(light));
  return true;
}

}  // namespace radiant
