#pragma once
// The GGX / Trowbridge-Reitz microfacet distribution (roughness alpha_x along the tangent x,
// alpha_y along y; isotropic when they are equal) with the Smith height-correlated
// masking-shadowing term and Heitz's (2018) sampling of the normals visible from wo.
// Directions are in the local frame, z = the macro normal.
//   D(h)  = 1 / (pi ax ay (hx^2/ax^2 + hy^2/ay^2 + hz^2)^2)   (integrates to 1 over projected h)
//         = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2)     when ax = ay = alpha
//   G1(w) = 1 / (1 + Lambda(w)),  Lambda(w) = (sqrt(1 + (ax^2 wx^2 + ay^2 wy^2) / wz^2) - 1) / 2
//   G(wo, wi) = 1 / (1 + Lambda(wo) + Lambda(wi))
// A reflection lobe built on it is f = F D G / (4 cos_o cos_i); sampling h from the visible
// normals and reflecting wo gives pdf(wi) = G1(wo) D(h) / (4 cos_o) and the weight
// f cos_i / pdf = F G / G1(wo).

#include <algorithm>
#include <cmath>

#include "radiant/math/vec.h"

namespace radiant {

// Below this alpha the lobe is narrower than float can resolve well; roughness 0 is a delta
// lobe in the models that allow it.
inline constexpr float kMinAlpha = 1e-3f;

struct Ggx {
  float alpha_x = 0.1f, alpha_y = 0.1f;

  constexpr Ggx() = default;
  constexpr Ggx(float alpha) : alpha_x(alpha), alpha_y(alpha) {}  // NOLINT: isotropic, implicit on purpose
  constexpr Ggx(float ax, float ay) : alpha_x(ax), alpha_y(ay) {}

  float D(Vec3 h) const {
    if (h.z <= 0) return 0;
    const float x = h.x / alpha_x, y = h.y / alpha_y;
    const float t = x * x + y * y + h.z * h.z;
    return 1 / (kPi * alpha_x * alpha_y * t * t);
  }
  float lambda(Vec3 w) const {
    const float cos2 = w.z * w.z;
    if (cos2 <= 0) return 1e30f;
    const float x = alpha_x * w.x, y = alpha_y * w.y;
    return 0.5f * (std::sqrt(1 + (x * x + y * y) / cos2) - 1);
  }
  float G1(Vec3 w) const { return 1 / (1 + lambda(w)); }
  float G(Vec3 wo, Vec3 wi) const { return 1 / (1 + lambda(wo) + lambda(wi)); }

  // Density of the visible normal h seen from wo (wo.z > 0): G1(wo) max(0, wo.h) D(h) / wo.z.
  float visible_pdf(Vec3 wo, Vec3 h) const {
    return G1(wo) * std::max(0.0f, dot(wo, h)) * D(h) / wo.z;
  }
  // Density of wi = reflect(wo, h) for h from sample_visible_normal (wo, wi above).
  float reflection_pdf(Vec3 wo, Vec3 wi) const {
    const Vec3 h = normalize(wo + wi);
    const float wo_h = dot(wo, h);
    return wo_h > 0 ? visible_pdf(wo, h) / (4 * wo_h) : 0;
  }

  // Heitz 2018: stretch wo to the configuration alpha = 1, sample the projected hemisphere
  // that wo sees, unstretch.
  Vec3 sample_visible_normal(Vec3 wo, Vec2 u) const {
    const Vec3 v = normalize(Vec3(alpha_x * wo.x, alpha_y * wo.y, wo.z));
    const float len2 = v.x * v.x + v.y * v.y;
    const Vec3 t1 = len2 > 0 ? Vec3(-v.y, v.x, 0) / std::sqrt(len2) : Vec3(1, 0, 0);
    const Vec3 t2 = cross(v, t1);
    const float r = std::sqrt(u.x), phi = 2 * kPi * u.y;
    const float p1 = r * std::cos(phi);
    const float s = 0.5f * (1 + v.z);
    const float p2 = (1 - s) * std::sqrt(std::max(0.0f, 1 - p1 * p1)) + s * r * std::sin(phi);
    const Vec3 n = t1 * p1 + t2 * p2 + v * std::sqrt(std::max(0.0f, 1 - p1 * p1 - p2 * p2));
    return normalize(Vec3(alpha_x * n.x, alpha_y * n.y, std::max(1e-6f, n.z)));
  }
};

}  // namespace radiant
