#pragma once
// The modified, energy-conserving Phong model (Lafortune & Willems 1994): a Lambertian body
// plus a cos^n lobe about the mirror direction of wo,
//   f = kd / pi + ks (n + 2) / (2 pi) cos^n(alpha),   alpha between wi and mirror(wo).
// The (n + 2) / (2 pi) makes the lobe's cosine-weighted albedo exactly ks at normal
// incidence; elsewhere part of the lobe dips below the horizon and the albedo is less, so
// kd + ks <= 1 per channel conserves energy (the scene loader enforces it). Reciprocal:
// dot(mirror(wo), wi) = dot(wo, mirror(wi)).

#include <algorithm>
#include <cmath>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/bsdf.h"
#include "radiant/math/frame.h"
#include "radiant/math/sampling.h"

namespace radiant {

struct Phong {
  Rgb kd{0.5f};
  Rgb ks{0.5f};
  float exponent = 32;

  float lobe(Vec3 wo, Vec3 wi) const {
    // At most 1: rounding can put a sampled mirror direction a hair past it, and 1.0000001
    // to the power 1e9 overflows.
    const float c = std::min(1.0f, dot(mirror_about_normal(wo), wi));
    return c > 0 ? (exponent + 2) * (0.5f * kInvPi) * std::pow(c, exponent) : 0;
  }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi) || wo.z <= 0) return Rgb(0);
    return kd * kInvPi + ks * lobe(wo, wi);
  }

  // Probability of sampling the specular lobe rather than the body.
  float specular_probability() const {
    const float d = kd.luminance(), s = ks.luminance();
    return d + s > 0 ? s / (d + s) : 0;
  }

  float pdf(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi) || wo.z <= 0) return 0;
    const float ps = specular_probability();
    return (1 - ps) * cosine_hemisphere_pdf(wi.z) +
           ps * power_cosine_pdf(dot(mirror_about_normal(wo), wi), exponent);
  }

  static constexpr bool kPicksLobe = true;
  BsdfSample sample(Vec3 wo, float u_lobe, Vec2 u) const {
    if (wo.z <= 0) return {};
    const Vec3 wi = u_lobe < specular_probability()
                        ? Frame::from_normal(mirror_about_normal(wo)).to_world(sample_power_cosine(u, exponent))
                        : sample_cosine_hemisphere(u);
    if (wi.z <= 0) return {};  // the lobe reaches below the horizon: no reflection there
    const float p = pdf(wo, wi);
    if (p <= 0) return {};
    return {wi, eval(wo, wi) * (wi.z / p), p, flags()};
  }

  // Exact at normal incidence (the lobe is then centred on the normal), estimated elsewhere.
  Rgb albedo(Vec3 wo) const {
    if (wo.z <= 0) return Rgb(0);
    if (wo.x == 0 && wo.y == 0) return kd + ks;
    return estimate_albedo(*this, wo);
  }
  std::uint8_t flags() const { return kBsdfDiffuse | kBsdfGlossy | kBsdfReflection; }
};

}  // namespace radiant
