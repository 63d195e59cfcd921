#pragma once
// Opacity masks in the rasterizer: a fragment where a mesh's mask (material/opacity.h) lets
// light through is discarded before the depth test writes it, in the camera's view and in
// every shadow map alike. Fractional opacity keeps that fraction of fragments, hashed from
// the pixel and the triangle (screen-door transparency), so a half-opaque leaf casts half a
// shadow once the shadow map's filter averages neighbouring texels.

#include <cstdint>
#include <vector>

#include "radiant/geometry/surface_uv.h"
#include "radiant/material/opacity.h"
#include "radiant/scene/scene.h"

namespace radiant::raster {

struct FragmentMask {
  const TriangleMesh* mesh = nullptr;
  const std::vector<Material>* materials = nullptr;
  const std::vector<Texture>* textures = nullptr;

  // Whether the fragment of `face` at barycentric weights w (of its vertices 1 and 2) drawn
  // at pixel (x, y) is kept.
  bool keeps(std::uint32_t face, Vec2 w, int x, int y) const {
    const Material& m = (*materials)[mesh->face_material[face]];
    if (m.maps.opacity < 0) return true;
    const float a = opacity_at(m, *textures, uv_at(*mesh, face, w.x, w.y));
    return stops_at(a, (std::uint64_t(std::uint32_t(x)) << 32 | std::uint32_t(y)) ^ (std::uint64_t(face) * 0x9e3779b97f4a7c15ULL));
  }
};

// One mask per mesh of `scene` (in the order of scene.meshes): its own where it has a masked
// material, else one that mask_of() reads as none.
inline std::vector<FragmentMask> fragment_masks(const Scene& scene) {
  std::vector<FragmentMask> masks(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (has_opacity_mask(scene.meshes[m], scene.materials))
      masks[m] = {&scene.meshes[m], &scene.materials, &scene.textures};
  return masks;
}
inline const FragmentMask* mask_of(const std::vector<FragmentMask>& masks, std::size_t m) {
  return masks[m].mesh ? &masks[m] : nullptr;
}

}  // namespace radiant::raster
