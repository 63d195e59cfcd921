#pragma once
// Rough glass: a GGX microfacet boundary that reflects and refracts (Walter, Marschner, Li and
// Torrance 2007), each microfacet a smooth Fresnel interface. eta = IOR inside / IOR outside;
// like Dielectric it handles both sides itself (wo.z > 0 is outside). With h the microfacet
// normal (the generalised half vector, h ~ -(eta_o wo + eta_i wi) for refraction):
//   reflection:  f = R D(h) G / (4 |cos_o cos_i|)
//   refraction:  f = T (1 - F) D(h) G |wi.h| |wo.h| / (|cos_o cos_i| (wi.h + wo.h / e)^2) / e^2
// with e = eta_i / eta_o, the IOR of wi's side over wo's: the 1 / e^2 transports radiance,
// not flux (Veach 1997, 5.2), as Dielectric's refracted weight does. Microfacets that face
// away from wo or wi give nothing. Sampling draws h from the normals visible from wo (Heitz
// 2018), then reflects with probability F and refracts otherwise. R and T tint the two lobes
// (Mitsuba's specular_reflectance and specular_transmittance); they are 1 for clear glass.
// eta must not be 1: an index-matched boundary refracts wi = -wo, where the half vector
// vanishes; glass() below gives the smooth model, which passes such light straight through.
// Single scattering: light that bounces between microfacets is lost. The microfacets follow
// GGX or, with `beckmann`, the Beckmann distribution (Mitsuba's default); anisotropic when
// roughness_v >= 0 (roughness along dpdu, roughness_v along y), as Conductor.

#include <algorithm>
#include <cmath>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/beckmann.h"
#include "radiant/material/bsdf.h"
#include "radiant/material/fresnel.h"
#include "radiant/material/microfacet.h"

namespace radiant {

struct RoughDielectric {
  float eta = 1.5f;
  float roughness = 0.1f;  // GGX alpha, at least kMinAlpha
  Rgb specular_reflectance{1}, specular_transmittance{1};  // tints; not the model's main colour
  bool beckmann = false;  // the microfacets' distribution: GGX, or Beckmann (sampled by D cos)
  float roughness_v = -1;  // negative: isotropic

  bool anisotropic() const { return roughness_v >= 0; }
  float alpha_x() const { return std::max(roughness, kMinAlpha); }
  float alpha_y() const { return anisotropic() ? std::max(roughness_v, kMinAlpha) : alpha_x(); }
  Ggx ggx() const { return {alpha_x(), alpha_y()}; }
  Beckmann beckmann_distribution() const { return {alpha_x(), alpha_y()}; }
  float D(Vec3 h) const { return beckmann ? beckmann_distribution().D(h) : ggx().D(h); }
  float G(Vec3 wo, Vec3 wi) const { return beckmann ? beckmann_distribution().G(wo, wi) : ggx().G(wo, wi); }
  // The density of the microfacet normal h that sample() draws: GGX's visible normals
  // seen from wo, G1(wo) |wo.h| D(h) / |wo.z|, or Beckmann's D(h) cos theta_h.
  float normal_pdf(Vec3 wo, Vec3 h) const {
    if (beckmann) return beckmann_distribution().D(h) * h.z;
    const Ggx g = ggx();
    return g.G1(wo) * std::abs(dot(wo, h)) * g.D(h) / std::abs(wo.z);
  }

  // The microfacet normal (upper hemisphere) that takes wo to wi, and e = IOR of wi's side
  // over wo's; false where no microfacet does (or it faces away from either direction).
  bool half_vector(Vec3 wo, Vec3 wi, Vec3& h, float& e) const {
    if (wo.z == 0 || wi.z == 0) return false;
    const bool reflect = wo.z * wi.z > 0;
    e = reflect ? 1 : (wo.z > 0 ? eta : 1 / eta);
    h = wi * e + wo;
    const float len2 = length_squared(h);
    if (!(len2 > 0)) return false;
    h = h * (1 / std::sqrt(len2));
    if (h.z < 0) h = -h;
    return dot(h, wi) * wi.z > 0 && dot(h, wo) * wo.z > 0;
  }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    Vec3 h;
    float e;
    if (!half_vector(wo, wi, h, e)) return Rgb(0);
    const float f = fresnel_dielectric(dot(wo, h), eta);
    const float dg = D(h) * G(wo, wi);
    if (wo.z * wi.z > 0) return specular_reflectance * (f * dg / (4 * std::abs(wo.z * wi.z)));
    const float wi_h = dot(wi, h), wo_h = dot(wo, h);
    const float denominator = wi_h + wo_h / e;
    return specular_transmittance *
           ((1 - f) * dg * std::abs(wi_h * wo_h) / (std::abs(wo.z * wi.z) * denominator * denominator) / (e * e));
  }

  float pdf(Vec3 wo, Vec3 wi) const {
    Vec3 h;
    float e;
    if (!half_vector(wo, wi, h, e)) return 0;
    const float f = fresnel_dielectric(dot(wo, h), eta);
    const float visible = normal_pdf(wo, h);
    if (wo.z * wi.z > 0) return f * visible / (4 * std::abs(dot(wo, h)));
    const float wi_h = dot(wi, h), denominator = wi_h + dot(wo, h) / e;
    return (1 - f) * visible * std::abs(wi_h) / (denominator * denominator);
  }

  static constexpr bool kPicksLobe = true;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const {
    if (wo.z == 0) return {};
    // The normals visible from wo's side, turned to the upper hemisphere (GGX), or all of
    // them by D cos (Beckmann).
    const Vec3 h = beckmann ? beckmann_distribution().sample_normal(u) : ggx().sample_visible_normal(wo.z > 0 ? wo : -wo, u);
    const float wo_h = dot(wo, h);
    if (wo_h * wo.z <= 0) return {};
    const float f = fresnel_dielectric(wo_h, eta);
    Vec3 wi;
    if (u_lobe < f) {
      wi = h * (2 * wo_h) - wo;
      if (wi.z * wo.z <= 0) return {};
    } else {
      const float e = wo.z > 0 ? eta : 1 / eta;
      const auto t = refract(wo, wo_h > 0 ? h : -h, e);
      if (!t || t->z * wo.z >= 0) return {};
      wi = *t;
    }
    const float p = pdf(wo, wi);
    if (!(p > 0)) return {};
    const std::uint8_t lobe = kBsdfGlossy | (wi.z * wo.z > 0 ? kBsdfReflection : kBsdfTransmission);
    return {wi, eval(wo, wi) * (std::abs(wi.z) / p), p, lobe};
  }

  // The integral of f |cos theta_i| over the sphere, as sample() defines it (so including the
  // radiance scaling of the refracted part, as Dielectric::albedo does).
  Rgb albedo(Vec3 wo) const { return wo.z == 0 ? Rgb(0) : estimate_albedo(*this, wo); }
  std::uint8_t flags() const { return kBsdfGlossy | kBsdfReflection | kBsdfTransmission; }
};

}  // namespace radiant
