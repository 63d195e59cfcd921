#pragma once
// The lobes that Mitsuba 3's `principled` and `principledthin` BSDFs are built from (Burley,
// "Physically Based Shading at Disney", 2012, and "Extending the Disney BRDF to a BSDF with
// Integrated Subsurface Scattering", 2015), with the formulas, constants and quirks as Mitsuba 3
// defines them (src/bsdfs/principled.cpp, principledthin.cpp, principledhelpers.h), so that a
// scene converted from Mitsuba looks the same. Everything is in the local frame (z = normal);
// o is the direction to the viewer (wo), i the direction to the light (wi).
//
//   Schlick weight          w(c) = (1 - c)^5, c clamped to [0, 1]
//   specular <-> eta        R0 = 0.08 specular = ((eta - 1) / (eta + 1))^2,
//                           eta = 2 / (1 - sqrt(0.08 specular)) - 1   (0.5 -> 1.5)
//   GGX alphas              a = roughness^2, aspect = sqrt(1 - 0.9 anisotropic),
//                           alpha_x = max(1e-3, a / aspect), alpha_y = max(1e-3, a aspect)
//   Disney diffuse          (1 - w_o / 2)(1 - w_i / 2) + Rr (w_o + w_i + w_o w_i (Rr - 1)) with
//                           Rr = 2 roughness cos_d^2 (cos_d = h.i), i.e. Burley 2012's
//                           (1 + (Fd90 - 1) w_o)(1 + (Fd90 - 1) w_i), Fd90 = 1/2 + Rr, split as
//                           Burley 2015 splits it; `flatness` blends it towards Hanrahan-Krueger's
//                           1.25 (Fss (1 / (cos_o + cos_i) - 1/2) + 1/2), Fss from Fss90 = Rr / 2
//   sheen                   sheen w(cos_d) lerp(1, base / lum(base), sheen_tint)   (no 1/pi)
//   clearcoat               clearcoat / 4 Schlick(0.04) D_GTR1(h) G1(o) G1(i), with alpha
//                           lerp(0.1, 0.001, gloss) for D and a fixed 0.25 for the separable GGX
//                           masking. Mitsuba's term has no 1 / (4 cos_o cos_i): its smith_ggx1
//                           is the plain G1, where Disney's BRDF Explorer folds 1 / (2 cos) into
//                           each factor. So this clearcoat is 4 cos_o cos_i times Disney's (at
//                           normal incidence its albedo is about F0 = 0.04 at clearcoat 1, where
//                           Disney's is 0.01); we keep Mitsuba's.
// Mitsuba's Smith term for the main lobes is the separable G1(o) G1(i), not the height-correlated
// one of microfacet.h; principled_g() below is it.

#include <algorithm>
#include <cmath>

#include "radiant/color/rgb.h"
#include "radiant/material/microfacet.h"
#include "radiant/math/vec.h"

namespace radiant {

inline float schlick_weight(float c) {
  const float m = std::clamp(1 - c, 0.0f, 1.0f);
  const float m2 = m * m;
  return m2 * m2 * m;
}

// Mitsuba's Schlick weight for a boundary of relative IOR eta (inside / outside) seen at cos_i
// from the micro normal (negative: from inside). Seen from the denser side the weight follows the
// refracted angle, and is 1 beyond the critical angle, so the approximation keeps total internal
// reflection.
inline float principled_schlick_weight(float cos_i, float eta) {
  const float eta_it = cos_i >= 0 ? eta : 1 / eta;
  if (eta_it > 1) return schlick_weight(std::abs(cos_i));
  const float cos_t2 = 1 - (1 - cos_i * cos_i) / (eta_it * eta_it);
  return schlick_weight(std::sqrt(std::max(0.0f, cos_t2)));
}
inline float principled_schlick(float r0, float cos_i, float eta) {
  return r0 + (1 - r0) * principled_schlick_weight(cos_i, eta);
}
inline Rgb principled_schlick(Rgb r0, float cos_i, float eta) {
  const float w = principled_schlick_weight(cos_i, eta);
  return r0 + (Rgb(1) - r0) * w;
}

// Normal-incidence reflectance of a boundary of relative IOR eta.
inline float r0_from_eta(float eta) {
  const float t = (eta - 1) / (eta + 1);
  return t * t;
}
// Mitsuba's `specular` parameter as an IOR: R0 = 0.08 specular.
inline float principled_eta_from_specular(float specular) {
  return 2 / (1 - std::sqrt(0.08f * specular)) - 1;
}

// The base colour normalised by its luminance (its hue), white when it is black. Mitsuba uses
// Rec.709 weights 0.212671, 0.715160, 0.072169; Rgb::luminance's rounded ones differ by < 1e-5.
inline Rgb principled_tint(Rgb base_color) {
  const float lum = base_color.luminance();
  return lum > 0 ? base_color / lum : Rgb(1);
}

// Disney's roughness (perceptual) and anisotropy as GGX alphas along the tangent and bitangent.
inline Ggx principled_ggx(float roughness, float anisotropic) {
  const float a = roughness * roughness;
  const float aspect = std::sqrt(1 - 0.9f * anisotropic);
  return {std::max(kMinAlpha, a / aspect), std::max(kMinAlpha, a * aspect)};
}

// Separable Smith masking-shadowing, as Mitsuba's MicrofacetDistribution::G; the callers check
// that each direction sees the front of the micro normal.
inline float principled_g(const Ggx& g, Vec3 o, Vec3 i) { return g.G1(o) * g.G1(i); }

// Disney diffuse with retro-reflection and the fake subsurface blend, times 1/pi (the base
// colour and the lobe weight are the caller's). cos_d is the cosine between h and either
// direction.
inline float disney_diffuse(float cos_o, float cos_i, float cos_d, float roughness, float flatness) {
  const float wo = schlick_weight(std::abs(cos_o)), wi = schlick_weight(std::abs(cos_i));
  const float rr = 2 * roughness * cos_d * cos_d;
  float f = (1 - 0.5f * wo) * (1 - 0.5f * wi) + rr * (wo + wi + wo * wi * (rr - 1));
  if (flatness > 0) {
    const float fss90 = 0.5f * rr;
    const float fss = (1 + (fss90 - 1) * wo) * (1 + (fss90 - 1) * wi);
    const float ss = 1.25f * (fss * (1 / (std::abs(cos_o) + std::abs(cos_i)) - 0.5f) + 0.5f);
    f += flatness * (ss - f);
  }
  return f * kInvPi;
}

// The sheen lobe's colour: white blended towards the base colour's hue.
inline Rgb sheen_color(Rgb base_color, float sheen_tint) {
  return Rgb(1) + (principled_tint(base_color) - Rgb(1)) * sheen_tint;
}

// Berry's distribution (Burley's GTR with exponent 1), normalised over projected micro normals:
//   D(h) = (alpha^2 - 1) / (pi ln(alpha^2) (1 + (alpha^2 - 1) cos^2 theta_h)),
// sampled by D cos theta_h: cos^2 theta_h = (1 - alpha^(2 (1 - u))) / (1 - alpha^2).
struct Gtr1 {
  float alpha = 0.1f;

  static Gtr1 clearcoat(float gloss) { return {0.1f + (0.001f - 0.1f) * gloss}; }
  float D(Vec3 h) const {
    if (h.z <= 0) return 0;
    const float a2 = alpha * alpha;
    return (a2 - 1) / (kPi * std::log(a2) * (1 + (a2 - 1) * h.z * h.z));
  }
  float pdf(Vec3 h) const { return D(h) * h.z; }
  Vec3 sample(Vec2 u) const {
    const float a2 = alpha * alpha;
    const float cos2 = (1 - std::pow(a2, 1 - u.y)) / (1 - a2);
    const float cos_t = std::sqrt(std::max(0.0f, cos2)), sin_t = std::sqrt(std::max(0.0f, 1 - cos2));
    const float phi = 2 * kPi * u.x;
    return {std::cos(phi) * sin_t, std::sin(phi) * sin_t, cos_t};
  }
};

// The clearcoat's masking: isotropic GGX G1 with alpha fixed at 0.25 (Burley 2012).
inline float clearcoat_g1(Vec3 w) {
  const float c2 = w.z * w.z;
  if (c2 <= 0) return 0;
  const float tan2 = (1 - c2) / c2;
  return 2 / (1 + std::sqrt(1 + 0.0625f * tan2));
}

// f of the clearcoat lobe for a reflection pair with half vector h (o.h > 0, i.h > 0). eta is
// the base's IOR, which Mitsuba's Schlick term consults (it only matters when eta < 1).
inline float clearcoat_f(Vec3 o, Vec3 i, Vec3 h, float clearcoat, float gloss, float eta) {
  const float fresnel = principled_schlick(0.04f, dot(o, h), eta);
  return 0.25f * clearcoat * fresnel * Gtr1::clearcoat(gloss).D(h) * clearcoat_g1(o) * clearcoat_g1(i);
}

// Mitsuba's smooth dielectric Fresnel term (fresnel.h's without its clamp of cos_i to 1, so
// that non-unit vectors give what Mitsuba gives; identical for unit vectors).
inline float principled_fresnel_dielectric(float cos_i, float eta) {
  if (cos_i < 0) {
    eta = 1 / eta;
    cos_i = -cos_i;
  }
  const float sin2_t = (1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return 1;
  const float cos_t = std::sqrt(1 - sin2_t);
  const float rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const float rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return 0.5f * (rs * rs + rp * rp);
}

// Rough refraction (Walter et al. 2007) for a pair o, i on opposite sides with micro normal h
// and e = IOR of i's side over o's: the solid-angle Jacobian |d h / d i| without its D, and f's
// geometric factor |o.h i.h| / (|cos_o cos_i| (o.h + e i.h)^2), which carries radiance's
// 1 / e^2 (Mitsuba's TransportMode::Radiance), as RoughDielectric does.
inline float refraction_jacobian(float o_h, float i_h, float e) {
  const float d = o_h + e * i_h;
  return e * e * std::abs(i_h) / (d * d);
}
inline float refraction_factor(Vec3 o, Vec3 i, float o_h, float i_h, float e) {
  const float d = o_h + e * i_h;
  return std::abs(o_h * i_h) / (std::abs(o.z * i.z) * d * d);
}

}  // namespace radiant
