#pragma once
// Lambertian body plus a specular lobe about the mirror direction, energy-normalised:
//   phong: f = kd / pi + ks (n + 2) / (2 pi) cos^n(alpha), alpha between wi and mirror(wo)
//   blinn: f = kd / pi + ks (n + 8) / (8 pi) (n.h)^n,      h the half vector of wo and wi
// (the modified Phong model of Lafortune & Willems; the Blinn normalisation is the usual
// approximation). Energy needs kd + ks <= 1 per channel; the scene loader enforces it.

#include <cmath>

#include "radiant/material/bsdf.h"
#include "radiant/math/frame.h"
#include "radiant/math/sampling.h"

namespace radiant {

enum class PhongLobe { kPhong, kBlinn };

struct Phong {
  Rgb kd{0.5f};
  Rgb ks{0.5f};
  float exponent = 32;
  PhongLobe lobe = PhongLobe::kPhong;

  // The specular lobe's shape, without ks.
  float specular_lobe(Vec3 wo, Vec3 wi) const {
    if (lobe == PhongLobe::kPhong) {
      const Vec3 r{-wo.x, -wo.y, wo.z};
      const float c = dot(r, wi);
      return c > 0 ? (exponent + 2) * (0.5f * kInvPi) * std::pow(c, exponent) : 0;
    }
    const Vec3 h = normalize(wo + wi);
    return h.z > 0 ? (exponent + 8) * (0.125f * kInvPi) * std::pow(h.z, exponent) : 0;
  }

  Rgb eval(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi) || wo.z <= 0) return Rgb(0);
    return kd * kInvPi + ks * specular_lobe(wo, wi);
  }

  // Probability of picking the specular lobe when sampling.
  float specular_weight() const {
    const float d = kd.luminance(), s = ks.luminance();
    return d + s > 0 ? s / (d + s) : 0;
  }

  float specular_pdf(Vec3 wo, Vec3 wi) const {
    if (lobe == PhongLobe::kPhong) {
      const Vec3 r{-wo.x, -wo.y, wo.z};
      return power_cosine_pdf(dot(r, wi), exponent);
    }
    const Vec3 h = normalize(wo + wi);
    const float wo_h = dot(wo, h);
    return wo_h > 0 ? power_cosine_pdf(h.z, exponent) / (4 * wo_h) : 0;
  }

  float pdf(Vec3 wo, Vec3 wi) const {
    if (!same_hemisphere(wo, wi) || wo.z <= 0) return 0;
    const float ps = specular_weight();
    return (1 - ps) * cosine_hemisphere_pdf(wi.z) + ps * specular_pdf(wo, wi);
  }

  BsdfSample sample(Vec3 wo, Vec2 u) const {
    if (wo.z <= 0) return {};
    const float ps = specular_weight();
    Vec3 wi;
    if (u.x < ps) {
      const Vec2 v{u.x / ps, u.y};
      if (lobe == PhongLobe::kPhong) {
        wi = Frame::from_normal({-wo.x, -wo.y, wo.z}).to_world(sample_power_cosine(v, exponent));
      } else {
        const Vec3 h = sample_power_cosine(v, exponent);
        wi = reflect(wo, h);
      }
    } else {
      const Vec2 v{(u.x - ps) / (1 - ps), u.y};
      wi = sample_cosine_hemisphere(v);
    }
    if (wi.z <= 0) return {};
    const float p = pdf(wo, wi);
    if (p <= 0) return {};
    return {wi, eval(wo, wi) * (wi.z / p), p, kBsdfGlossy | kBsdfDiffuse | kBsdfReflection};
  }
};

}  // namespace radiant
