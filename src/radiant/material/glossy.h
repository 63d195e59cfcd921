#pragma once
// A fuzzy mirror: a GGX microfacet lobe with a constant (tint) reflectance instead of a
// Fresnel term, f = R D G / (4 cos_o cos_i). Roughness is GGX's alpha: 0.001 is all but a
// mirror, 1 a faint, broad sheen. Reciprocal; its albedo is at most R (less where G masks).

#include <algorithm>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/bsdf.h"
#include "radiant/material/microfacet.h"

namespace radiant {

struct Glossy {
  Rgb reflectance{0.9f};
  float roughness = 0.1f;

  Ggx distribution() const { return {std::max(roughness, kMinAlpha)}; }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return Rgb(0);
    const Ggx g = distribution();
    const Vec3 h = normalize(wo + wi);
    return reflectance * (g.D(h) * g.G(wo, wi) / (4 * wo.z * wi.z));
  }
  float pdf(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return 0;
    return distribution().reflection_pdf(wo, wi);
  }
  static constexpr bool kPicksLobe = false;
  BsdfSample sample(Vec3 wo, float /*u_lobe*/, Vec2 u) const {
    if (wo.z <= 0) return {};
    const Ggx g = distribution();
    const Vec3 wi = reflect(wo, g.sample_visible_normal(wo, u));
    if (wi.z <= 0) return {};
    const float p = g.reflection_pdf(wo, wi);
    if (p <= 0) return {};
    return {wi, reflectance * (g.G(wo, wi) / g.G1(wo)), p, flags()};
  }
  Rgb albedo(Vec3 wo) const { return wo.z > 0 ? estimate_albedo(*this, wo) : Rgb(0); }
  std::uint8_t flags() const { return kBsdfGlossy | kBsdfReflection; }
};

}  // namespace radiant
