#pragma once
// Normalised Blinn-Phong: a Lambertian body plus a lobe in the half vector h of wo and wi,
//   f = kd / pi + ks c(n) (n.h)^n,   c(n) = (n + 2)(n + 4) / (8 pi (2^(-n/2) + n)).
// c(n) is the exact normalisation (Giesen 2009) that makes the lobe's cosine-weighted albedo
// ks at normal incidence, where it is largest; the popular (n + 8) / (8 pi) overshoots it by
// up to 7.5% (n ~ 10). So kd + ks <= 1 conserves energy. Reciprocal: h is symmetric.

#include <cmath>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/bsdf.h"
#include "radiant/math/sampling.h"

namespace radiant {

struct Blinn {
  Rgb kd{0.5f};
  Rgb ks{0.5f};
  float exponent = 32;

  static float normalization(float n) {
    return (n + 2) * (n + 4) / (8 * kPi * (std::exp2(-0.5f * n) + n));
  }

  float lobe(Vec3 wo, Vec3 wi) const {
    const Vec3 h = normalize(wo + wi);
    return h.z > 0 ? normalization(exponent) * std::pow(h.z, exponent) : 0;
  }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi) || wo.z <= 0) return Rgb(0);
    return kd * kInvPi + ks * lobe(wo, wi);
  }

  float specular_probability() const {
    const float d = kd.luminance(), s = ks.luminance();
    return d + s > 0 ? s / (d + s) : 0;
  }

  // The lobe samples h from (n + 1)/(2 pi) cos^n and reflects wo about it; the Jacobian of
  // h -> wi is 1 / (4 wo.h).
  float pdf(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi) || wo.z <= 0) return 0;
    const Vec3 h = normalize(wo + wi);
    const float wo_h = dot(wo, h);
    const float lobe_pdf = wo_h > 0 ? power_cosine_pdf(h.z, exponent) / (4 * wo_h) : 0;
    const float ps = specular_probability();
    return (1 - ps) * cosine_hemisphere_pdf(wi.z) + ps * lobe_pdf;
  }

  static constexpr bool kPicksLobe = true;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const {
    if (wo.z <= 0) return {};
    const Vec3 wi = u_lobe < specular_probability() ? reflect(wo, sample_power_cosine(u, exponent))
                                                    : sample_cosine_hemisphere(u);
    if (wi.z <= 0) return {};
    const float p = pdf(wo, wi);
    if (p <= 0) return {};
    return {wi, eval(wo, wi) * (wi.z / p), p, flags()};
  }

  // Exact at normal incidence (that is what c(n) normalises), estimated elsewhere.
  Rgb albedo(Vec3 wo) const {
    if (wo.z <= 0) return Rgb(0);
    if (wo.x == 0 && wo.y == 0) return kd + ks;
    return estimate_albedo(*this, wo);
  }
  std::uint8_t flags() const { return kBsdfDiffuse | kBsdfGlossy | kBsdfReflection; }
};

}  // namespace radiant
