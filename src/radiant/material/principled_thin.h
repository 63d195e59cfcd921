#pragma once
// Mitsuba 3's `principledthin` BSDF: Burley 2015's thin-surface variant of the Disney BSDF, a
// sheet with the same medium on both sides (leaves, paper, thin fabric, a soap film). It is
// symmetric: seen from below it is the same as from above, mirrored, so it handles both sides
// itself. In the frame turned to wo's side (wo.z > 0), with i_r = wi mirrored to wo's side,
// h = normalize(wo + i_r), st = spec_trans and dt = diff_trans / 2 (Mitsuba's diff_trans runs
// from 0 to 2):
//   reflection   st F_thin(wo.h) D G / (4 cos_o cos_i)
//                + (1 - st)(1 - dt) (base / pi disney_diffuse + sheen w(cos_d) c_sheen)
//   transmission st base (1 - F(wo.h)) D' G' / (4 cos_o |cos_i|)   (no bending: wi = mirror of a
//                reflection, through the sheet), D' the GGX of roughness (0.65 eta - 0.35)
//                roughness (Burley 2015, figure 15)
//                + (1 - st) dt base / pi                            (Lambertian transmission)
//   F_thin = lerp(F, Schlick(tint R0(eta)), spec_tint), F the exact dielectric Fresnel of eta.
// There is no metallic and no clearcoat, and no specular reflection without spec_trans (Mitsuba).
// Sampling picks specular reflection, specular transmission, cosine reflection and cosine
// transmission in proportion st/2 : st/2 : (1 - st)(1 - dt) : (1 - st) dt.

#include <algorithm>
#include <cmath>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/bsdf.h"
#include "radiant/material/microfacet.h"
#include "radiant/material/principled_lobes.h"
#include "radiant/math/sampling.h"

namespace radiant {

struct PrincipledThin {
  Rgb base_color{0.5f};
  float roughness = 0.5f;  // perceptual: GGX alpha = roughness^2
  float anisotropy = 0;    // Mitsuba's `anisotropic`
  float spec_trans = 0;
  float eta = 1.5f;        // of the sheet's material
  float spec_tint = 0;
  float sheen = 0;
  float sheen_tint = 0;
  float flatness = 0;
  float diff_trans = 0;    // 0..2, as Mitsuba: 0 all diffuse reflection, 2 all diffuse transmission

  Ggx reflection_distribution() const { return principled_ggx(roughness, anisotropy); }
  Ggx transmission_distribution() const { return principled_ggx((0.65f * eta - 0.35f) * roughness, anisotropy); }
  bool anisotropic() const {
    const Ggx g = reflection_distribution();
    return g.alpha_x != g.alpha_y;
  }
  float dt() const { return 0.5f * diff_trans; }

  // Lobe probabilities: specular reflection, specular transmission, diffuse reflection,
  // diffuse transmission (they sum to 1).
  struct LobeOdds {
    float reflect = 0, refract = 0, diffuse = 0, translucent = 0;
  };
  LobeOdds odds() const {
    const float st = std::clamp(spec_trans, 0.0f, 1.0f);
    LobeOdds p{0.5f * st, 0.5f * st, (1 - st) * (1 - dt()), (1 - st) * dt()};
    const float total = p.reflect + p.refract + p.diffuse + p.translucent;
    if (!(total > 0)) return {};
    const float s = 1 / total;
    return {p.reflect * s, p.refract * s, p.diffuse * s, p.translucent * s};
  }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (wo.z == 0 || wi.z == 0) return Rgb(0);
    const float side = wo.z > 0 ? 1.0f : -1.0f;
    const Vec3 o = wo * side, i = wi * side;
    const bool reflect = i.z > 0;
    const Vec3 h = normalize(o + Vec3(i.x, i.y, std::abs(i.z)));
    const float o_h = dot(o, h), i_h = dot(i, h);
    Rgb value(0);
    if (spec_trans > 0) {
      const float f = principled_fresnel_dielectric(o_h, eta);
      if (reflect && o_h > 0 && i_h > 0) {
        const Ggx g = reflection_distribution();
        const Rgb tinted = principled_schlick(principled_tint(base_color) * r0_from_eta(eta), o_h, eta);
        const Rgb f_thin = Rgb(f) + (tinted - Rgb(f)) * spec_tint;
        value += f_thin * (spec_trans * g.D(h) * principled_g(g, o, i) / (4 * o.z * i.z));
      } else if (!reflect && o_h > 0 && i_h < 0) {
        const Ggx g = transmission_distribution();
        value += base_color * (spec_trans * (1 - f) * g.D(h) * principled_g(g, o, i) / (4 * o.z * -i.z));
      }
    }
    if (spec_trans < 1) {
      if (reflect && dt() < 1) {
        const float w = (1 - spec_trans) * (1 - dt());
        value += base_color * (w * disney_diffuse(o.z, i.z, dot(h, i), roughness, flatness));
        if (sheen > 0) value += sheen_color(base_color, sheen_tint) * (w * sheen * schlick_weight(std::abs(dot(h, i))));
      } else if (!reflect && dt() > 0) {
        value += base_color * ((1 - spec_trans) * dt() * kInvPi);
      }
    }
    return value;
  }

  float pdf(Vec3 wo, Vec3 wi) const {
    if (wo.z == 0 || wi.z == 0) return 0;
    const float side = wo.z > 0 ? 1.0f : -1.0f;
    const Vec3 o = wo * side, i = wi * side;
    const bool reflect = i.z > 0;
    const LobeOdds p = odds();
    float density = reflect ? p.diffuse * cosine_hemisphere_pdf(i.z) : p.translucent * cosine_hemisphere_pdf(-i.z);
    if (spec_trans > 0) {
      const Vec3 i_r{i.x, i.y, std::abs(i.z)};
      const Vec3 h = normalize(o + i_r);
      const float o_h = dot(o, h), i_h = dot(i, h);
      const float jacobian = 1 / (4 * std::abs(dot(i_r, h)));
      if (reflect && o_h > 0 && i_h > 0) density += p.reflect * reflection_distribution().visible_pdf(o, h) * jacobian;
      if (!reflect && o_h > 0 && i_h < 0) density += p.refract * transmission_distribution().visible_pdf(o, h) * jacobian;
    }
    return density;
  }

  static constexpr bool kPicksLobe = true;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const {
    if (wo.z == 0) return {};
    const float side = wo.z > 0 ? 1.0f : -1.0f;
    const Vec3 o = wo * side;
    const LobeOdds p = odds();
    Vec3 i;
    std::uint8_t lobe;
    if (u_lobe < p.reflect + p.refract) {
      const bool through = u_lobe >= p.reflect;
      const Vec3 m = (through ? transmission_distribution() : reflection_distribution()).sample_visible_normal(o, u);
      if (dot(o, m) <= 0) return {};
      i = reflect(o, m);
      if (i.z <= 0) return {};
      if (through) i.z = -i.z;
      if (through && dot(i, m) >= 0) return {};  // the mirrored direction must leave through the facet's back
      lobe = kBsdfGlossy | (through ? kBsdfTransmission : kBsdfReflection);
    } else if (u_lobe < p.reflect + p.refract + p.diffuse) {
      i = sample_cosine_hemisphere(u);
      lobe = kBsdfDiffuse | kBsdfReflection;
    } else {
      i = -sample_cosine_hemisphere(u);
      lobe = kBsdfDiffuse | kBsdfTransmission;
    }
    const Vec3 wi = i * side;
    const float density = pdf(wo, wi);
    if (!(density > 0)) return {};
    return {wi, eval(wo, wi) * (std::abs(wi.z) / density), density, lobe};
  }

  Rgb albedo(Vec3 wo) const { return wo.z == 0 ? Rgb(0) : estimate_albedo(*this, wo); }
  std::uint8_t flags() const {
    std::uint8_t f = kBsdfNone;
    if (spec_trans > 0) f |= kBsdfGlossy | kBsdfReflection | kBsdfTransmission;
    if (spec_trans < 1 && dt() < 1) f |= kBsdfDiffuse | kBsdfReflection;
    if (spec_trans < 1 && dt() > 0) f |= kBsdfDiffuse | kBsdfTransmission;
    if (f == kBsdfNone) f = kBsdfGlossy | kBsdfReflection;
    return f;
  }
};

}  // namespace radiant
