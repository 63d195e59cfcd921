#include "radiant/material/opacity.h"

#include <algorithm>

namespace radiant {

float opacity_at(const Material& m, const std::vector<Texture>& textures, Vec2 uv) {
  if (m.maps.opacity < 0) return 1;
  const Rgb c = eval_texture(textures[std::size_t(m.maps.opacity)], uv);
  const float a = (c.r + c.g + c.b) / 3;
  return a >= 0 ? std::min(a, 1.0f) : 0.0f;  // NaN is a hole
}

bool has_opacity_mask(const TriangleMesh& mesh, const std::vector<Material>& materials) {
  return std::any_of(mesh.face_material.begin(), mesh.face_material.end(),
                     [&](std::uint32_t f) { return materials[f].maps.opacity >= 0; });
}

}  // namespace radiant
