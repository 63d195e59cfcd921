#pragma once
// The Beckmann microfacet distribution (roughness alpha_x along the tangent x, alpha_y along
// y), as Mitsuba's distribution="beckmann" and Cook-Torrance define it, with its exact Smith
// term:
//   D(h)      = exp(-(hx^2/ax^2 + hy^2/ay^2) / hz^2) / (pi ax ay hz^4)
//   Lambda(w) = (erf(a) - 1) / 2 + exp(-a^2) / (2 a sqrt(pi)),
//               a = wz / sqrt(ax^2 wx^2 + ay^2 wy^2)   (1 / (alpha tan theta) when isotropic)
// Normals are sampled from D cos theta_h: slopes (ax cos phi, ay sin phi) sqrt(-ln(1 - u))
// (isotropic: tan^2 theta_h = -alpha^2 ln(1 - u)), whose
// reflection density is D(h) cos theta_h / (4 |wo.h|): simpler than sampling the visible
// normals, which Beckmann has in no closed form, and unbiased all the same.

#include <algorithm>
#include <cmath>

#include "radiant/math/turns.h"
#include "radiant/math/vec.h"

namespace radiant {

struct Beckmann {
  float alpha_x = 0.1f, alpha_y = 0.1f;

  constexpr Beckmann() = default;
  constexpr Beckmann(float alpha) : alpha_x(alpha), alpha_y(alpha) {}  // NOLINT: isotropic, implicit on purpose
  constexpr Beckmann(float ax, float ay) : alpha_x(ax), alpha_y(ay) {}

  float D(Vec3 h) const {
    if (h.z <= 0) return 0;
    const float cos2 = h.z * h.z, x = h.x / alpha_x, y = h.y / alpha_y;
    return std::exp(-(x * x + y * y) / cos2) / (kPi * alpha_x * alpha_y * cos2 * cos2);
  }
  float lambda(Vec3 w) const {
    if (w.z == 0) return 1e30f;
    const float x = alpha_x * w.x, y = alpha_y * w.y;
    const float projected = std::sqrt(x * x + y * y);  // alpha tan theta times |cos theta|
    if (projected == 0) return 0;
    const float a = std::abs(w.z) / projected;
    if (a > 6) return 0;  // erf(a) = 1 and exp(-a^2) < 1e-15: no masking
    return 0.5f * (std::erf(a) - 1) + std::exp(-a * a) / (2 * a * std::sqrt(kPi));
  }
  float G1(Vec3 w) const { return 1 / (1 + lambda(w)); }
  float G(Vec3 wo, Vec3 wi) const { return 1 / (1 + lambda(wo) + lambda(wi)); }

  Vec3 sample_normal(Vec2 u) const {
    const float r = std::sqrt(-std::log(std::max(1e-30f, 1 - u.x)));
    const SinCos phi = sincos_turns(u.y);
    // The normal of the facet with slopes (sx, sy) is (-sx, -sy, 1) / |.|; the slope
    // distribution is symmetric, so the sign can go.
    return normalize(Vec3(r * alpha_x * phi.cos, r * alpha_y * phi.sin, 1));
  }
  // Density of wi = reflect(wo, h) for h from sample_normal (wo, wi above).
  float reflection_pdf(Vec3 wo, Vec3 wi) const {
    const Vec3 h = normalize(wo + wi);
    const float wo_h = dot(wo, h);
    return wo_h > 0 ? D(h) * h.z / (4 * wo_h) : 0;
  }
};

}  // namespace radiant
