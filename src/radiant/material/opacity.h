#pragma once
// Opacity masks (cut-outs: leaves, fences): where a material's opacity texture is 0 a surface
// is a hole that rays and fragments pass through. A fractional opacity a stops the fraction a
// of them, chosen by a hash of something that identifies the ray or fragment (pbrt-v4's
// stochastic alpha), so a half-opaque surface passes half the light with no extra sampling.

#include <cstdint>
#include <cstring>
#include <vector>

#include "radiant/geometry/mesh.h"
#include "radiant/material/material.h"
#include "radiant/material/texture.h"
#include "radiant/math/rng.h"

namespace radiant {

// The material's opacity at uv: its texture's mean channel clamped to [0, 1] (a point lookup:
// masks are tested where no footprint is known); 1 for a material without a mask.
float opacity_at(const Material& m, const std::vector<Texture>& textures, Vec2 uv);

// Whether a ray or fragment identified by `key` stops at a point of opacity `a`.
inline bool stops_at(float a, std::uint64_t key) {
  if (a >= 1) return true;
  if (a <= 0) return false;
  return float(mix_bits(key) >> 40) * 0x1p-24f < a;
}

// A key from a ray's origin and direction, the same for the same ray.
inline std::uint64_t ray_key(Vec3 o, Vec3 d) {
  float f[6] = {o.x, o.y, o.z, d.x, d.y, d.z};
  std::uint64_t key = 0;
  for (float x : f) {
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    key = mix_bits(key ^ bits);
  }
  return key;
}

// Whether any of the mesh's faces has a masked material.
bool has_opacity_mask(const TriangleMesh& mesh, const std::vector<Material>& materials);

}  // namespace radiant
