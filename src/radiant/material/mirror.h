#pragma once
// Perfect mirror: all light leaves in the mirror direction r = 2 (n.wo) n - wo, scaled by an
// RGB reflectance. A delta lobe: eval() and pdf() are 0, sample() returns the one direction.

#include "radiant/material/bsdf.h"

namespace radiant {

struct Mirror {
  Rgb reflectance{0.9f};

  Rgb eval(Vec3, Vec3) const { return Rgb(0); }
  float pdf(Vec3, Vec3) const { return 0; }
  static constexpr bool kPicksLobe = false;
  BsdfSample sample(Vec3 wo, float /*u_lobe*/, Vec2 /*u*/) const {
    if (wo.z <= 0) return {};
    return {mirror_about_normal(wo), reflectance, 1, flags()};
  }
  Rgb albedo(Vec3 wo) const { return wo.z > 0 ? reflectance : Rgb(0); }
  std::uint8_t flags() const { return kBsdfSpecular | kBsdfReflection; }
};

}  // namespace radiant
