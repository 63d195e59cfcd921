#pragma once
// Oren-Nayar (1994), the qualitative model of a rough diffuse surface: V-grooves with a
// Gaussian slope distribution of standard deviation sigma (radians), each groove Lambertian.
//   f = (rho / pi) (A + B max(0, cos(phi_i - phi_o)) sin(alpha) tan(beta)),
//   A = 1 - 0.5 sigma^2 / (sigma^2 + 0.33),  B = 0.45 sigma^2 / (sigma^2 + 0.09),
//   alpha = max(theta_i, theta_o), beta = min(theta_i, theta_o).
// Rough surfaces scatter back towards the light (the full moon, clay); sigma = 0 is Lambert.
// Symmetric in wi and wo, so reciprocal. Sampled by the cosine, as its f is bounded.

#include <algorithm>
#include <cmath>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/bsdf.h"
#include "radiant/math/sampling.h"

namespace radiant {

struct OrenNayar {
  Rgb reflectance{0.5f};
  float sigma = 0.35f;  // radians (20 degrees)

  float a() const { return 1 - 0.5f * sigma * sigma / (sigma * sigma + 0.33f); }
  float b() const { return 0.45f * sigma * sigma / (sigma * sigma + 0.09f); }

  // f / (rho / pi).
  float factor(Vec3 wo, Vec3 wi) const {
    const float sin_o = std::sqrt(std::max(0.0f, 1 - wo.z * wo.z));
    const float sin_i = std::sqrt(std::max(0.0f, 1 - wi.z * wi.z));
    const float sin_product = sin_i * sin_o;
    // cos(phi_i - phi_o) from the tangential components.
    const float cos_dphi = sin_product > 1e-7f ? (wi.x * wo.x + wi.y * wo.y) / sin_product : 0;
    // sin(alpha) tan(beta): alpha the larger angle, beta the smaller (larger cosine).
    const float sin_alpha_tan_beta = std::max(sin_i, sin_o) * std::min(sin_i, sin_o) / std::max(wi.z, wo.z);
    return a() + b() * std::max(0.0f, cos_dphi) * sin_alpha_tan_beta;
  }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return Rgb(0);
    return reflectance * (kInvPi * factor(wo, wi));
  }
  float pdf(Vec3 wo, Vec3 wi) const {
    return wo.z > 0 && wi.z > 0 ? cosine_hemisphere_pdf(wi.z) : 0;
  }
  static constexpr bool kPicksLobe = false;
  BsdfSample sample(Vec3 wo, float /*u_lobe*/, Vec2 u) const {
    if (wo.z <= 0) return {};
    const Vec3 wi = sample_cosine_hemisphere(u);
    if (wi.z <= 0) return {};
    return {wi, reflectance * factor(wo, wi), cosine_hemisphere_pdf(wi.z), flags()};
  }
  Rgb albedo(Vec3 wo) const {
    if (wo.z <= 0) return Rgb(0);
    return sigma == 0 ? reflectance : estimate_albedo(*this, wo);
  }
  std::uint8_t flags() const { return kBsdfDiffuse | kBsdfReflection; }
};

}  // namespace radiant
