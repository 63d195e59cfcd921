#pragma once
// Smooth glass: an exact-Fresnel boundary that reflects a fraction R and refracts T = 1 - R,
// both delta lobes; beyond the critical angle (from inside) R = 1, total internal reflection.
// eta = IOR inside / IOR outside. It handles both sides itself: wo.z > 0 is outside,
// wo.z < 0 inside, so integrators must not flip its frame. sample() picks reflection with
// probability R, so a reflected sample weighs 1 and a refracted one 1/eta'^2, eta' the IOR of
// the side the light comes from (wi's) over the side it goes to (wo's): radiance, not flux, is
// transported, and it changes by (eta_o / eta_i)^2 across the boundary (Veach 1997, 5.2).

#include <cmath>

#include "radiant/material/bsdf.h"
#include "radiant/material/fresnel.h"

namespace radiant {

struct Dielectric {
  float eta = 1.5f;

  // IOR of wi's side over wo's side, for a refracted wi.
  float relative_eta(Vec3 wo) const { return wo.z > 0 ? eta : 1 / eta; }

  Rgb eval(Vec3, Vec3) const { return Rgb(0); }
  float pdf(Vec3, Vec3) const { return 0; }

  static constexpr bool kPicksLobe = true;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 /*u*/) const {
    if (wo.z == 0) return {};
    const float r = fresnel_dielectric(wo.z, eta);
    if (u_lobe < r)
      return {mirror_about_normal(wo), Rgb(1), r, kBsdfSpecular | kBsdfReflection};
    const float e = relative_eta(wo);
    const Vec3 n{0, 0, wo.z > 0 ? 1.0f : -1.0f};
    const auto wt = refract(wo, n, e);
    if (!wt) return {};  // only reached through rounding: r is 1 beyond the critical angle
    return {*wt, Rgb(1 / (e * e)), 1 - r, kBsdfSpecular | kBsdfTransmission};
  }
  // The integral of f |cos theta_i| as sample() defines it: R + T / eta'^2. (The energy
  // fractions R + T sum to 1; the 1/eta'^2 is radiance compression, see above.)
  Rgb albedo(Vec3 wo) const {
    if (wo.z == 0) return Rgb(0);
    const float r = fresnel_dielectric(wo.z, eta), e = relative_eta(wo);
    return Rgb(r + (1 - r) / (e * e));
  }
  std::uint8_t flags() const { return kBsdfSpecular | kBsdfReflection | kBsdfTransmission; }
};

}  // namespace radiant
