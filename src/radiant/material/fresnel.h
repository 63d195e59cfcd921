#pragma once
// Fresnel reflectance of smooth interfaces, exact (no Schlick): the fraction of light a flat
// boundary reflects, unpolarised (the mean of the s and p polarisations).

#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>

#include "radiant/color/rgb.h"
#include "radiant/math/vec.h"

namespace radiant {

struct Polarized {
  float s = 0, p = 0;  // perpendicular and parallel to the plane of incidence
  float average() const { return 0.5f * (s + p); }
};

// Dielectric boundary, eta = IOR of the far side / IOR of the near side, for light arriving at
// cos_i from the normal. cos_i < 0 means the light comes from the far side (the inside), and
// the boundary is seen with 1 / eta. Beyond the critical angle everything is reflected.
inline Polarized fresnel_dielectric_polarized(float cos_i, float eta) {
  if (cos_i < 0) {
    eta = 1 / eta;
    cos_i = -cos_i;
  }
  cos_i = std::min(cos_i, 1.0f);
  const float sin2_t = (1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return {1, 1};  // total internal reflection
  const float cos_t = std::sqrt(1 - sin2_t);
  const float rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const float rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return {rs * rs, rp * rp};
}
inline float fresnel_dielectric(float cos_i, float eta) {
  return fresnel_dielectric_polarized(cos_i, eta).average();
}

// Conductor with complex IOR eta + i k (relative to the outside medium), per channel: the same
// formula with a complex refractive index, so the transmitted "cosine" is complex too.
inline float fresnel_complex(float cos_i, std::complex<float> eta) {
  cos_i = std::clamp(cos_i, 0.0f, 1.0f);
  const float sin2_i = 1 - cos_i * cos_i;
  const std::complex<float> cos_t = std::sqrt(1.0f - sin2_i / (eta * eta));
  const std::complex<float> rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const std::complex<float> rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return 0.5f * (std::norm(rs) + std::norm(rp));
}
inline Rgb fresnel_conductor(float cos_i, Rgb eta, Rgb k) {
  return {fresnel_complex(cos_i, {eta.r, k.r}), fresnel_complex(cos_i, {eta.g, k.g}),
          fresnel_complex(cos_i, {eta.b, k.b})};
}

// Refraction of w (pointing away from the surface, on the side n points to) through a boundary
// with relative IOR eta = far side / near side. Nothing on total internal reflection.
inline std::optional<Vec3> refract(Vec3 w, Vec3 n, float eta) {
  const float cos_i = dot(n, w);
  const float sin2_t = std::max(0.0f, 1 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1) return std::nullopt;
  const float cos_t = std::sqrt(1 - sin2_t);
  return -w / eta + n * (cos_i / eta - cos_t);
}

}  // namespace radiant
