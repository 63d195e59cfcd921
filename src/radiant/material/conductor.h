#pragma once
// Metal: a complex IOR eta + i k per channel, with the exact conductor Fresnel term. The
// reflection carries the metal's colour; nothing is transmitted (absorbed within a skin depth).
//   roughness 0: a delta mirror lobe with weight F(cos theta_o);
//   roughness > 0: a microfacet lobe f = F(wo.h) D G / (4 cos_o cos_i), alpha = roughness,
//   GGX (sampling its visible normals) or Beckmann (sampling D cos, beckmann.h).
// Anisotropic when roughness_v >= 0: alpha is `roughness` along the tangent (the shading
// frame's x, dpdu: Mitsuba's alpha_u, pbrt's uroughness) and roughness_v along y.

#include <algorithm>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/beckmann.h"
#include "radiant/material/bsdf.h"
#include "radiant/material/conductor_ior.h"
#include "radiant/material/fresnel.h"
#include "radiant/material/microfacet.h"

namespace radiant {

struct Conductor {
  Rgb eta = kConductorIors[0].eta;  // gold
  Rgb k = kConductorIors[0].k;
  float roughness = 0;
  bool beckmann = false;   // the microfacet distribution: GGX, or Beckmann
  float roughness_v = -1;  // negative: isotropic, the same as roughness

  bool smooth() const { return roughness <= 0 && roughness_v <= 0; }
  bool anisotropic() const { return roughness_v >= 0; }
  float alpha_x() const { return std::max(roughness, kMinAlpha); }
  float alpha_y() const { return anisotropic() ? std::max(roughness_v, kMinAlpha) : alpha_x(); }
  Ggx distribution() const { return {alpha_x(), alpha_y()}; }
  Beckmann beckmann_distribution() const { return {alpha_x(), alpha_y()}; }
  Rgb fresnel(float cos_i) const { return fresnel_conductor(cos_i, eta, k); }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (smooth() || wo.z <= 0 || wi.z <= 0) return Rgb(0);
    const Vec3 h = normalize(wo + wi);
    const float dg = beckmann ? beckmann_distribution().D(h) * beckmann_distribution().G(wo, wi)
                              : distribution().D(h) * distribution().G(wo, wi);
    return fresnel(dot(wo, h)) * (dg / (4 * wo.z * wi.z));
  }
  float pdf(Vec3 wo, Vec3 wi) const {
    if (smooth() || wo.z <= 0 || wi.z <= 0) return 0;
    return beckmann ? beckmann_distribution().reflection_pdf(wo, wi) : distribution().reflection_pdf(wo, wi);
  }
  static constexpr bool kPicksLobe = false;
  BsdfSample sample(Vec3 wo, float /*u_lobe*/, Vec2 u) const {
    if (wo.z <= 0) return {};
    if (smooth()) return {mirror_about_normal(wo), fresnel(wo.z), 1, flags()};
    if (beckmann) {
      const Beckmann b = beckmann_distribution();
      const Vec3 h = b.sample_normal(u);
      if (dot(wo, h) <= 0) return {};
      const Vec3 wi = reflect(wo, h);
      if (wi.z <= 0) return {};
      const float p = b.reflection_pdf(wo, wi);
      if (!(p > 0)) return {};
      return {wi, eval(wo, wi) * (wi.z / p), p, flags()};
    }
    const Ggx g = distribution();
    const Vec3 h = g.sample_visible_normal(wo, u);
    const Vec3 wi = reflect(wo, h);
    if (wi.z <= 0) return {};
    const float p = g.reflection_pdf(wo, wi);
    if (p <= 0) return {};
    return {wi, fresnel(dot(wo, h)) * (g.G(wo, wi) / g.G1(wo)), p, flags()};
  }
  Rgb albedo(Vec3 wo) const {
    if (wo.z <= 0) return Rgb(0);
    return smooth() ? fresnel(wo.z) : estimate_albedo(*this, wo);
  }
  std::uint8_t flags() const {
    return static_cast<std::uint8_t>((smooth() ? kBsdfSpecular : kBsdfGlossy) | kBsdfReflection);
  }
};

}  // namespace radiant
