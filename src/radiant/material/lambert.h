#pragma once
// Lambertian reflector: f = rho / pi, the same in every direction.

#include "radiant/material/bsdf.h"
#include "radiant/math/sampling.h"

namespace radiant {

struct Lambert {
  Rgb albedo{0.5f};

  Rgb eval(Vec3 wo, Vec3 wi) const {
    return same_hemisphere(wo, wi) && wo.z > 0 ? albedo * kInvPi : Rgb(0);
  }
  float pdf(Vec3 wo, Vec3 wi) const {
    return same_hemisphere(wo, wi) && wo.z > 0 ? cosine_hemisphere_pdf(wi.z) : 0;
  }
  BsdfSample sample(Vec3 wo, Vec2 u) const {
    if (wo.z <= 0) return {};
    const Vec3 wi = sample_cosine_hemisphere(u);
    const float p = cosine_hemisphere_pdf(wi.z);
    if (p <= 0) return {};
    return {wi, albedo, p, kBsdfDiffuse | kBsdfReflection};  // (rho/pi) cos / (cos/pi) = rho
  }
  Rgb directional_albedo(Vec3 /*wo*/) const { return albedo; }
};

}  // namespace radiant
