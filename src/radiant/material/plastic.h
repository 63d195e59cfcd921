#pragma once
// Plastic, paint, varnished wood: a dielectric coating (IOR eta, default 1.5) over a Lambertian
// body. The coating reflects a Fresnel-weighted specular lobe in the colour of the light
// (white); the body, in the material's colour, receives only what the coating transmits on the
// way in and returns only what it transmits on the way out:
//   f = f_coat + (diffuse / pi) (1 - F(cos_i)) (1 - F(cos_o))
//   f_coat: smooth (roughness 0) a delta mirror lobe of weight F(cos_o);
//           rough a GGX lobe F(wo.h) D G / (4 cos_o cos_i), alpha = roughness.
// Reciprocal, and energy-consistent: the body's albedo (1 - F(cos_o)) diffuse (1 - F_avg) fits
// in what the coating leaves. Light scattered back down by the coating's underside is dropped
// (a few percent darker than a full multiple-scattering layer model; documented).

#include <algorithm>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/bsdf.h"
#include "radiant/material/fresnel.h"
#include "radiant/material/microfacet.h"
#include "radiant/math/sampling.h"

namespace radiant {

struct Plastic {
  Rgb diffuse{0.5f};
  float roughness = 0;
  float eta = 1.5f;

  bool smooth() const { return roughness <= 0; }
  Ggx distribution() const { return {std::max(roughness, kMinAlpha)}; }

  Rgb body(Vec3 wo, Vec3 wi) const {
    return diffuse * (kInvPi * (1 - fresnel_dielectric(wi.z, eta)) * (1 - fresnel_dielectric(wo.z, eta)));
  }
  float coat(Vec3 wo, Vec3 wi) const {  // the rough coating's f (white)
    const Ggx g = distribution();
    const Vec3 h = normalize(wo + wi);
    return fresnel_dielectric(dot(wo, h), eta) * g.D(h) * g.G(wo, wi) / (4 * wo.z * wi.z);
  }

  // Chance of sampling the coating: its reflectance against what the body returns.
  float coat_probability(Vec3 wo) const {
    const float f = fresnel_dielectric(wo.z, eta);
    const float b = (1 - f) * diffuse.luminance();
    return f + b > 0 ? f / (f + b) : 1;
  }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return Rgb(0);
    const Rgb b = body(wo, wi);
    return smooth() ? b : b + Rgb(coat(wo, wi));
  }
  float pdf(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return 0;
    const float pc = coat_probability(wo);
    const float body_pdf = (1 - pc) * cosine_hemisphere_pdf(wi.z);
    return smooth() ? body_pdf : body_pdf + pc * distribution().reflection_pdf(wo, wi);
  }
  static constexpr bool kPicksLobe = true;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const {
    if (wo.z <= 0) return {};
    const float pc = coat_probability(wo);
    if (u_lobe < pc && smooth()) {
      const float f = fresnel_dielectric(wo.z, eta);
      return {mirror_about_normal(wo), Rgb(f / pc), pc, kBsdfSpecular | kBsdfReflection};
    }
    const Vec3 wi = u_lobe < pc ? reflect(wo, distribution().sample_visible_normal(wo, u))
                                : sample_cosine_hemisphere(u);
    if (wi.z <= 0) return {};
    const float p = pdf(wo, wi);
    if (p <= 0) return {};
    const std::uint8_t lobe = u_lobe < pc ? kBsdfGlossy : kBsdfDiffuse;
    return {wi, eval(wo, wi) * (wi.z / p), p, static_cast<std::uint8_t>(lobe | kBsdfReflection)};
  }
  Rgb albedo(Vec3 wo) const { return wo.z > 0 ? estimate_albedo(*this, wo) : Rgb(0); }
  std::uint8_t flags() const {
    return static_cast<std::uint8_t>(kBsdfDiffuse | kBsdfReflection | (smooth() ? kBsdfSpecular : kBsdfGlossy));
  }
};

}  // namespace radiant
