#pragma once
// Lambertian reflector: f = rho / pi, the same in every direction. Sampled by the cosine, so
// every sample carries exactly rho.

#include "radiant/material/bsdf.h"
#include "radiant/math/sampling.h"

namespace radiant {

struct Lambert {
  Rgb reflectance{0.5f};

  Rgb eval(Vec3 wo, Vec3 wi) const {
    return same_hemisphere(wo, wi) && wo.z > 0 ? reflectance * kInvPi : Rgb(0);
  }
  float pdf(Vec3 wo, Vec3 wi) const {
    return same_hemisphere(wo, wi) && wo.z > 0 ? cosine_hemisphere_pdf(wi.z) : 0;
  }
  static constexpr bool kPicksLobe = false;
  BsdfSample sample(Vec3 wo, float /*u_lobe*/, Vec2 u) const {
    if (wo.z <= 0) return {};
    const Vec3 wi = sample_cosine_hemisphere(u);
    const float p = cosine_hemisphere_pdf(wi.z);
    if (p <= 0) return {};
    return {wi, reflectance, p, flags()};  // (rho/pi) cos / (cos/pi) = rho
  }
  Rgb albedo(Vec3 wo) const { return wo.z > 0 ? reflectance : Rgb(0); }
  std::uint8_t flags() const { return kBsdfDiffuse | kBsdfReflection; }
};

}  // namespace radiant
