#pragma once
// What every BSDF model shares. A BSDF works in its local shading frame (z = normal);
// wo and wi both point away from the surface. Every model M in the Bsdf variant has
//   Rgb eval(Vec3 wo, Vec3 wi) const        f(wo, wi); 0 for delta lobes. The caller
//                                            multiplies by |cos theta_i|.
//   float pdf(Vec3 wo, Vec3 wi) const       solid-angle density of sample(); 0 for delta lobes
//   BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const
//                                            u_lobe picks a lobe, u warps the direction
//   static constexpr bool kPicksLobe         whether sample() reads u_lobe (more than one
//                                            lobe); integrators draw the number only then
//   Rgb albedo(Vec3 wo) const                directional albedo: integral of f |cos theta_i|
//   std::uint8_t flags() const               the union of the lobes' BsdfFlags

#include <cmath>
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
  // f |cos theta_i| / pdf. For a delta lobe: the lobe's weight (e.g. the Fresnel reflectance)
  // divided by the probability of having picked that lobe.
  Rgb value;
  // Solid-angle density; for a delta lobe the discrete probability of picking it.
  // 0 means no sample was produced.
  float pdf = 0;
  std::uint8_t flags = kBsdfNone;
  bool valid() const { return pdf > 0; }
  bool is_delta() const { return (flags & kBsdfSpecular) != 0; }
};

// Local-frame helpers.
inline float cos_theta(Vec3 w) { return w.z; }
inline float abs_cos_theta(Vec3 w) { return std::abs(w.z); }
inline bool same_hemisphere(Vec3 a, Vec3 b) { return a.z * b.z > 0; }
// The mirror direction of w about the normal (0, 0, 1).
constexpr Vec3 mirror_about_normal(Vec3 w) { return {-w.x, -w.y, w.z}; }

}  // namespace radiant
