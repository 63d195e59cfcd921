#pragma once
// The Beckmann microfacet distribution (isotropic, roughness alpha), as Mitsuba's
// distribution="beckmann" and Cook-Torrance define it, with its exact Smith term:
//   D(h)      = exp(-tan^2 theta_h / alpha^2) / (pi alpha^2 cos^4 theta_h)
//   Lambda(w) = (erf(a) - 1) / 2 + exp(-a^2) / (2 a sqrt(pi)),  a = 1 / (alpha tan theta)
// Normals are sampled from D cos theta_h (tan^2 theta_h = -alpha^2 ln(1 - u)), whose
// reflection density is D(h) cos theta_h / (4 |wo.h|): simpler than sampling the visible
// normals, which Beckmann has in no closed form, and unbiased all the same.

#include <algorithm>
#include <cmath>

#include "radiant/math/turns.h"
#include "radiant/math/vec.h"

namespace radiant {

struct Beckmann {
  float alpha = 0.1f;

  float D(Vec3 h) const {
    if (h.z <= 0) return 0;
    const float cos2 = h.z * h.z, tan2 = std::max(0.0f, 1 - cos2) / cos2, a2 = alpha * alpha;
    return std::exp(-tan2 / a2) / (kPi * a2 * cos2 * cos2);
  }
  float lambda(Vec3 w) const {
    const float cos2 = w.z * w.z;
    if (cos2 <= 0) return 1e30f;
    const float tan_theta = std::sqrt(std::max(0.0f, 1 - cos2) / cos2);
    if (tan_theta == 0) return 0;
    const float a = 1 / (alpha * tan_theta);
    if (a > 6) return 0;  // erf(a) = 1 and exp(-a^2) < 1e-15: no masking
    return 0.5f * (std::erf(a) - 1) + std::exp(-a * a) / (2 * a * std::sqrt(kPi));
  }
  float G1(Vec3 w) const { return 1 / (1 + lambda(w)); }
  float G(Vec3 wo, Vec3 wi) const { return 1 / (1 + lambda(wo) + lambda(wi)); }

  Vec3 sample_normal(Vec2 u) const {
    const float tan2 = -alpha * alpha * std::log(std::max(1e-30f, 1 - u.x));
    const float cos_theta = 1 / std::sqrt(1 + tan2), sin_theta = std::sqrt(std::max(0.0f, 1 - cos_theta * cos_theta));
    const SinCos phi = sincos_turns(u.y);
    return {sin_theta * phi.cos, sin_theta * phi.sin, cos_theta};
  }
  // Density of wi = reflect(wo, h) for h from sample_normal (wo, wi above).
  float reflection_pdf(Vec3 wo, Vec3 wi) const {
    const Vec3 h = normalize(wo + wi);
    const float wo_h = dot(wo, h);
    return wo_h > 0 ? D(h) * h.z / (4 * wo_h) : 0;
  }
};

}  // namespace radiant
