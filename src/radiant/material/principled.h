#pragma once
// Mitsuba 3's `principled` BSDF: the Disney BRDF (Burley 2012) with the 2015 paper's specular
// transmission, as Mitsuba defines it (lobes and their formulas in principled_lobes.h). With
// brdf = (1 - metallic)(1 - spec_trans) and bsdf = (1 - metallic) spec_trans, seen from outside
// (wo.z > 0):
//   f = brdf base / pi disney_diffuse + sheen (1 - metallic) w(cos_d) c_sheen      (diffuse side)
//     + F_p(wo.h) D G / (4 cos_o cos_i)                                            (main specular)
//     + clearcoat lobe                                                             (outside only)
//     + bsdf sqrt(base) (1 - F(wo.h)) D G |o.h i.h| / (|cos_o cos_i| (o.h + e i.h)^2)  (refraction)
//   F_p = (1 - metallic)(1 - spec_tint) F + metallic Schlick(base) + (1 - metallic) spec_tint
//         Schlick(tint R0(eta)), F the exact dielectric Fresnel term of eta;
// D is anisotropic GGX (principled_ggx), G Mitsuba's separable Smith term. Seen from inside (wo.z
// < 0, only when spec_trans > 0) the surface is a rough dielectric boundary of weight bsdf:
// reflection bsdf F D G / (4 |cos_o cos_i|) and the refraction above; no diffuse, sheen or coat.
// Without spec_trans nothing is transmitted and the back is black (Mitsuba's principled is
// one-sided), so the integrators flip the frame to the viewer for two-sided materials.
// Lobes are sampled as Mitsuba does: one micro normal from GGX's visible normals, then diffuse
// : clearcoat : refraction : reflection in proportion brdf : clearcoat / 4 : bsdf (1 - F) :
// 1 - bsdf (1 - F) outside, F : 1 - F inside; the weight is f |cos| / pdf of the whole mixture.
// Not energy-conserving where Disney's is not: the diffuse lobe is not reduced by the specular
// (a white base reflects more than 1 at some angles; tests/material/principled_test.cpp).

#include <algorithm>
#include <cmath>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/bsdf.h"
#include "radiant/material/fresnel.h"
#include "radiant/material/microfacet.h"
#include "radiant/material/principled_lobes.h"
#include "radiant/math/sampling.h"

namespace radiant {

struct Principled {
  Rgb base_color{0.5f};
  float roughness = 0.5f;    // perceptual: GGX alpha = roughness^2
  float anisotropy = 0;      // Mitsuba's `anisotropic`, 0..1; the tangent (x) gets the larger alpha
  float metallic = 0;
  float spec_trans = 0;
  float eta = 1.5f;          // inside / outside; principled_eta_from_specular(specular) for `specular`
  float spec_tint = 0;
  float sheen = 0;
  float sheen_tint = 0;
  float clearcoat = 0;
  float clearcoat_gloss = 0;
  float flatness = 0;

  Ggx distribution() const { return principled_ggx(roughness, anisotropy); }
  bool anisotropic() const {
    const Ggx g = distribution();
    return g.alpha_x != g.alpha_y;
  }
  bool transmissive() const { return spec_trans > 0; }
  float brdf_weight() const { return (1 - metallic) * (1 - spec_trans); }
  float bsdf_weight() const { return (1 - metallic) * spec_trans; }

  // The specular lobe's colour for a reflection with wo.h = cos_oh (front side).
  Rgb front_fresnel(float f_dielectric, float cos_oh) const {
    const float eta_it = cos_oh >= 0 ? eta : 1 / eta;
    Rgb f = Rgb((1 - metallic) * (1 - spec_tint) * f_dielectric);
    if (metallic > 0) f += principled_schlick(base_color, cos_oh, eta) * metallic;
    if (spec_tint > 0) f += principled_schlick(principled_tint(base_color) * r0_from_eta(eta_it), cos_oh, eta) * ((1 - metallic) * spec_tint);
    return f;
  }

  // Where the lobe-selection probabilities of both sides live: the chances of reflection,
  // refraction, clearcoat and diffuse for a micro normal whose dielectric Fresnel term is f.
  struct LobeOdds {
    float reflect = 0, refract = 0, coat = 0, diffuse = 0;
  };
  LobeOdds odds(bool front, float f) const {
    const float bsdf = spec_trans > 0 ? bsdf_weight() : 0;
    LobeOdds p;
    if (front) {
      p = {1 - bsdf * (1 - f), bsdf * (1 - f), 0.25f * clearcoat, brdf_weight()};
    } else {
      p = {f, spec_trans > 0 ? 1 - f : 0, 0, 0};
    }
    const float total = p.reflect + p.refract + p.coat + p.diffuse;
    if (!(total > 0)) return {};
    const float s = 1 / total;
    return {p.reflect * s, p.refract * s, p.coat * s, p.diffuse * s};
  }

  // The micro normal (upper hemisphere) of the pair and, for refraction, e = IOR of wi's side
  // over wo's. False for grazing wo or wi.
  bool half_vector(Vec3 wo, Vec3 wi, Vec3& h, float& e) const {
    if (wo.z == 0 || wi.z == 0) return false;
    const bool reflect = wo.z * wi.z > 0;
    e = reflect ? 1 : (wo.z > 0 ? eta : 1 / eta);
    h = wo + wi * e;
    const float len2 = length_squared(h);
    if (!(len2 > 0)) return false;
    h = h * (1 / std::sqrt(len2));
    if (h.z < 0) h = -h;
    return true;
  }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    const bool front = wo.z > 0;
    if (!front && !(transmissive() && bsdf_weight() > 0)) return Rgb(0);
    Vec3 h;
    float e;
    if (!half_vector(wo, wi, h, e)) return Rgb(0);
    const float side = front ? 1.0f : -1.0f;
    const float o_h = dot(wo, h), i_h = dot(wi, h);
    const float f = principled_fresnel_dielectric(o_h, eta);
    const Ggx g = distribution();
    Rgb value(0);
    if (wo.z * wi.z > 0) {
      if (o_h * side > 0 && i_h * side > 0) {
        const float dg = g.D(h) * principled_g(g, wo, wi) / (4 * std::abs(wo.z * wi.z));
        value += (front ? front_fresnel(f, o_h) : Rgb(bsdf_weight() * f)) * dg;
        if (front && clearcoat > 0) value += Rgb(clearcoat_f(wo, wi, h, clearcoat, clearcoat_gloss, eta));
      }
      const float brdf = brdf_weight();
      if (front && brdf > 0) {
        const float cos_d = dot(h, wi);
        value += base_color * (brdf * disney_diffuse(wo.z, wi.z, cos_d, roughness, flatness));
        if (sheen > 0) value += sheen_color(base_color, sheen_tint) * (sheen * (1 - metallic) * schlick_weight(std::abs(cos_d)));
      }
      return value;
    }
    const float bsdf = bsdf_weight();
    if (!transmissive() || !(bsdf > 0) || !(o_h * side > 0 && i_h * side < 0) || !(f < 1)) return Rgb(0);
    const float t = bsdf * (1 - f) * g.D(h) * principled_g(g, wo, wi) * refraction_factor(wo, wi, o_h, i_h, e);
    return Rgb(std::sqrt(base_color.r), std::sqrt(base_color.g), std::sqrt(base_color.b)) * t;
  }

  float pdf(Vec3 wo, Vec3 wi) const {
    const bool front = wo.z > 0;
    if (!front && !(transmissive() && bsdf_weight() > 0)) return 0;
    Vec3 h;
    float e;
    if (!half_vector(wo, wi, h, e)) return 0;
    const float side = front ? 1.0f : -1.0f;
    const float o_h = dot(wo, h), i_h = dot(wi, h);
    const LobeOdds p = odds(front, principled_fresnel_dielectric(o_h, eta));
    const Vec3 v = front ? wo : -wo;  // the normals visible from wo's side
    const Ggx g = distribution();
    if (wo.z * wi.z > 0) {
      float density = p.diffuse * cosine_hemisphere_pdf(std::abs(wi.z));
      if (o_h * side > 0 && i_h * side > 0) {
        const float jacobian = 1 / (4 * std::abs(i_h));
        density += p.reflect * g.visible_pdf(v, h) * jacobian;
        if (p.coat > 0) density += p.coat * Gtr1::clearcoat(clearcoat_gloss).pdf(h) * jacobian;
      }
      return density;
    }
    if (!(o_h * side > 0 && i_h * side < 0)) return 0;
    return p.refract * g.visible_pdf(v, h) * refraction_jacobian(o_h, i_h, e);
  }

  static constexpr bool kPicksLobe = true;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const {
    const bool front = wo.z > 0;
    if (wo.z == 0 || (!front && !(transmissive() && bsdf_weight() > 0))) return {};
    const float side = front ? 1.0f : -1.0f;
    const Vec3 v = wo * side;
    const Vec3 m = distribution().sample_visible_normal(v, u);
    const float o_m = dot(wo, m);
    const LobeOdds p = odds(front, principled_fresnel_dielectric(o_m, eta));
    Vec3 wi;
    std::uint8_t lobe;
    if (u_lobe < p.diffuse) {
      wi = sample_cosine_hemisphere(u);
      lobe = kBsdfDiffuse | kBsdfReflection;
    } else if (u_lobe < p.diffuse + p.coat) {
      const Vec3 mc = Gtr1::clearcoat(clearcoat_gloss).sample(u);
      if (dot(wo, mc) <= 0) return {};
      wi = reflect(wo, mc);
      if (wi.z <= 0) return {};
      lobe = kBsdfGlossy | kBsdfReflection;
    } else if (u_lobe < p.diffuse + p.coat + p.refract) {
      const float e = front ? eta : 1 / eta;
      if (o_m * side <= 0) return {};
      const auto t = refract(wo, m * side, e);
      if (!t || t->z * wo.z >= 0) return {};
      wi = *t;
      lobe = kBsdfGlossy | kBsdfTransmission;
    } else {
      if (o_m * side <= 0) return {};  // wo must see the micro normal's front
      wi = reflect(wo, m);
      if (wi.z * wo.z <= 0) return {};
      lobe = kBsdfGlossy | kBsdfReflection;
    }
    const float density = pdf(wo, wi);
    if (!(density > 0)) return {};
    return {wi, eval(wo, wi) * (std::abs(wi.z) / density), density, lobe};
  }

  Rgb albedo(Vec3 wo) const {
    if (wo.z == 0 || (wo.z < 0 && !(transmissive() && bsdf_weight() > 0))) return Rgb(0);
    return estimate_albedo(*this, wo);
  }
  std::uint8_t flags() const {
    std::uint8_t f = kBsdfGlossy | kBsdfReflection;
    if (brdf_weight() > 0) f |= kBsdfDiffuse;
    if (transmissive()) f |= kBsdfTransmission;
    return f;
  }
};

}  // namespace radiant
