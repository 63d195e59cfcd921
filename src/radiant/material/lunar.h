#pragma once
// The moon is not Lambertian. Lommel-Seeliger: single scattering in a half-space of isotropic
// scatterers of single-scattering albedo w,
//   f = (w / 4 pi) / (mu_i + mu_o),   mu = cos theta.
// Lit from behind the viewer (mu_i = mu_o) the radiance f mu_i is the same all over the disk,
// so the full moon looks flat where a Lambertian sphere darkens towards its limb.
// Optionally Hapke (1981/1986) on top: isotropic phase function, an opposition surge
// B(g) = B0 / (1 + tan(g/2) / h) in the phase angle g between wi and wo, and multiple
// scattering through Chandrasekhar's H function in Hapke's (2002) approximation
// H(x) = 1 / (1 - w x (r0 + (1 - 2 r0 x) / 2 ln((1 + x) / x))), r0 = (1 - g) / (1 + g),
// g = sqrt(1 - w), good to 1% (the older (1 + 2x) / (1 + 2x sqrt(1 - w)) overshoots: albedo
// 1.04 at w = 1):
//   f = (w / 4 pi) / (mu_i + mu_o) ((1 + B(g)) + H(mu_i) H(mu_o) - 1).
// With B0 = 0 and H = 1 (single scattering) it is Lommel-Seeliger. Both are reciprocal. The
// surge adds light near opposition beyond what the half-space model conserves: it is a
// phenomenological term (shadow hiding), so Hapke with B0 > 0 is not energy-bounded.

#include <algorithm>
#include <cmath>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/bsdf.h"
#include "radiant/math/sampling.h"

namespace radiant {

struct Lunar {
  Rgb single_scattering_albedo{0.9f};  // w, per channel
  bool hapke = false;
  float opposition_amplitude = 1.0f;   // B0 (Hapke only)
  float opposition_width = 0.06f;      // h (Hapke only); the Moon's is about 0.06

  static float chandrasekhar_h(float x, float w) {
    if (x <= 0) return 1;
    const float gamma = std::sqrt(std::max(0.0f, 1 - w));
    const float r0 = (1 - gamma) / (1 + gamma);
    return 1 / (1 - w * x * (r0 + 0.5f * (1 - 2 * r0 * x) * std::log1p(1 / x)));
  }
  float opposition_surge(Vec3 wo, Vec3 wi) const {
    // tan(g/2) = |wo - wi| / |wo + wi|, exact at opposition where 1 - cos g underflows.
    const float tan_half_g = length(wo - wi) / std::max(1e-12f, length(wo + wi));
    return opposition_amplitude / (1 + tan_half_g / opposition_width);
  }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return Rgb(0);
    const float single = 1 / (4 * kPi * (wi.z + wo.z));
    if (!hapke) return single_scattering_albedo * single;
    const float surge = opposition_surge(wo, wi);
    Rgb f;
    for (int c = 0; c < 3; ++c) {
      const float w = single_scattering_albedo[c];
      const float multiple = chandrasekhar_h(wi.z, w) * chandrasekhar_h(wo.z, w) - 1;
      (c == 0 ? f.r : c == 1 ? f.g : f.b) = w * single * (1 + surge + multiple);
    }
    return f;
  }
  float pdf(Vec3 wo, Vec3 wi) const {
    return wo.z > 0 && wi.z > 0 ? cosine_hemisphere_pdf(wi.z) : 0;
  }
  static constexpr bool kPicksLobe = false;
  BsdfSample sample(Vec3 wo, float /*u_lobe*/, Vec2 u) const {
    if (wo.z <= 0) return {};
    const Vec3 wi = sample_cosine_hemisphere(u);
    const float p = cosine_hemisphere_pdf(wi.z);
    if (p <= 0) return {};
    return {wi, eval(wo, wi) * (wi.z / p), p, flags()};
  }
  // Lommel-Seeliger in closed form: (w / 2)(1 - mu ln(1 + 1/mu)), mu = cos theta_o, from
  // 2 pi (w / 4 pi) times the integral over mu_i in [0, 1] of mu_i / (mu_i + mu).
  Rgb albedo(Vec3 wo) const {
    if (wo.z <= 0) return Rgb(0);
    if (hapke) return estimate_albedo(*this, wo);
    const float mu = wo.z;
    return single_scattering_albedo * (0.5f * (1 - mu * std::log1p(1 / mu)));
  }
  std::uint8_t flags() const { return kBsdfDiffuse | kBsdfReflection; }
};

}  // namespace radiant
