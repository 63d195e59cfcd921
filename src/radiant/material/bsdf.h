#pragma once
// What every BSDF model shares. A BSDF works in its local shading frame (z = normal);
// wo and wi both point away from the surface. eval() returns f(wo, wi), the BRDF value:
// the caller multiplies by |cos theta_i|.

#include <cstdint>

#include "radiant/color/rgb.h"
#include "radiant/math/vec.h"

namespace radiant {

enum BsdfFlags : std::uint8_t {
  kBsdfNone = 0,
  kBsdfDiffuse = 1 << 0,
  kBsdfGlossy = 1 << 1,
  kBsdfSpecular = 1 << 2,  // a delta lobe: eval() and pdf() are 0 for it, only sample() finds it
  kBsdfReflection = 1 << 3,
  kBsdfTransmission = 1 << 4,
};

struct BsdfSample {
  Vec3 wi;
  Rgb value;     // f * |cos theta_i| / pdf (for delta lobes: the reflectance / pdf)
  float pdf = 0; // 0 means no sample was produced
  std::uint8_t flags = kBsdfNone;
  bool valid() const { return pdf > 0; }
};

// Local-frame helpers.
inline float cos_theta(Vec3 w) { return w.z; }
inline bool same_hemisphere(Vec3 a, Vec3 b) { return a.z * b.z > 0; }

}  // namespace radiant
