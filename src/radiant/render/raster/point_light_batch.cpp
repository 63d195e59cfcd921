#include "radiant/render/raster/point_light_batch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "radiant/render/raster/shadow_maps.h"

namespace radiant::raster {

PointLightBatch PointLightBatch::of(const DeltaLights& lights) {
  PointLightBatch b;
  if (lights.points.empty() || !lights.distants.empty() || !lights.spots.empty()) return b;
  const std::size_t n = lights.points.size(), padded = (n + 7) / 8 * 8;
  for (std::vector<float>* v : {&b.x, &b.y, &b.z, &b.ax, &b.ay, &b.az, &b.two_sided, &b.r, &b.g, &b.b}) v->assign(padded, 0.0f);
  b.isotropic.assign(padded, 1.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const PointLight& l = lights.points[i];
    b.x[i] = l.position.x, b.y[i] = l.position.y, b.z[i] = l.position.z;
    if (l.cosine_axis) {
      b.ax[i] = l.cosine_axis->x, b.ay[i] = l.cosine_axis->y, b.az[i] = l.cosine_axis->z;
      b.isotropic[i] = 0;
      b.two_sided[i] = l.two_sided ? 1.0f : 0.0f;
    }
    b.r[i] = l.intensity.r, b.g[i] = l.intensity.g, b.b[i] = l.intensity.b;
  }
  b.count = n;
  return b;
}

namespace {

constexpr std::size_t kChunk = 32;  // sources whose shadow lookups are batched together

// The unshadowed weight of source i at p: profile(-w) max(0, ns.w) / r^2, w = (x_i - p) / r.
inline float weight_of(const PointLightBatch& b, std::size_t i, Vec3 p, Vec3 ns) {
  const float dx = b.x[i] - p.x, dy = b.y[i] - p.y, dz = b.z[i] - p.z;
  const float r2 = dx * dx + dy * dy + dz * dz;
  if (!(r2 > 0)) return 0;
  const float inv_r = 1 / std::sqrt(r2);
  const float wx = dx * inv_r, wy = dy * inv_r, wz = dz * inv_r;
  const float cos_r = std::max(0.0f, ns.x * wx + ns.y * wy + ns.z * wz);
  const float c = -(b.ax[i] * wx + b.ay[i] * wy + b.az[i] * wz);
  const float profile = b.isotropic[i] > 0 ? 1.0f : b.two_sided[i] > 0 ? std::abs(c) : std::max(0.0f, c);
  return profile * cos_r / r2;
}

}  // namespace

Rgb lambert_point_lights(Rgb rho, Vec3 p, Vec3 ns, Vec3 ng, const PointLightBatch& b, const ShadowMaps* shadows) {
  static const bool avx2 = detail::has_avx2();
  return avx2 ? detail::lambert_point_lights_avx2(rho, p, ns, ng, b, shadows)
              : detail::lambert_point_lights_sse(rho, p, ns, ng, b, shadows);
}

bool detail::has_avx2() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

Rgb detail::lambert_point_lights_sse(Rgb rho, Vec3 p, Vec3 ns, Vec3 ng, const PointLightBatch& b, const ShadowMaps* shadows) {
  float sum_r = 0, sum_g = 0, sum_b = 0;
  alignas(16) float weight[kChunk];
  std::uint32_t sources[kChunk];
  float visible[kChunk];
  for (std::size_t first = 0; first < b.count; first += kChunk) {
    const std::size_t n = std::min(kChunk, b.count - first);
    const std::size_t lanes = (n + 3) / 4 * 4;  // within the padding: first is a multiple of 4
#if defined(__SSE2__)
    const __m128 px = _mm_set1_ps(p.x), py = _mm_set1_ps(p.y), pz = _mm_set1_ps(p.z);
    const __m128 nx = _mm_set1_ps(ns.x), ny = _mm_set1_ps(ns.y), nz = _mm_set1_ps(ns.z);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), sign_bit = _mm_set1_ps(-0.0f);
    for (std::size_t k = 0; k < lanes; k += 4) {
      const std::size_t i = first + k;
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(&b.x[i]), px), dy = _mm_sub_ps(_mm_loadu_ps(&b.y[i]), py),
                   dz = _mm_sub_ps(_mm_loadu_ps(&b.z[i]), pz);
      const __m128 r2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      const __m128 valid = _mm_cmpgt_ps(r2, zero);
      const __m128 inv_r = _mm_div_ps(one, _mm_sqrt_ps(r2));
      const __m128 wx = _mm_mul_ps(dx, inv_r), wy = _mm_mul_ps(dy, inv_r), wz = _mm_mul_ps(dz, inv_r);
      const __m128 cos_r =
          _mm_max_ps(zero, _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, wx), _mm_mul_ps(ny, wy)), _mm_mul_ps(nz, wz)));
      const __m128 c = _mm_xor_ps(sign_bit, _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_loadu_ps(&b.ax[i]), wx),
                                                                  _mm_mul_ps(_mm_loadu_ps(&b.ay[i]), wy)),
                                                       _mm_mul_ps(_mm_loadu_ps(&b.az[i]), wz)));
      const __m128 two_sided = _mm_cmpgt_ps(_mm_loadu_ps(&b.two_sided[i]), zero);
      const __m128 isotropic = _mm_cmpgt_ps(_mm_loadu_ps(&b.isotropic[i]), zero);
      const __m128 cosine = _mm_or_ps(_mm_and_ps(two_sided, _mm_andnot_ps(sign_bit, c)), _mm_andnot_ps(two_sided, _mm_max_ps(zero, c)));
      const __m128 profile = _mm_or_ps(_mm_and_ps(isotropic, one), _mm_andnot_ps(isotropic, cosine));
      _mm_store_ps(weight + k, _mm_and_ps(valid, _mm_div_ps(_mm_mul_ps(profile, cos_r), r2)));
    }
#else
    for (std::size_t k = 0; k < lanes; ++k) weight[k] = weight_of(b, first + k, p, ns);
#endif
    if (shadows) {
      // Only where light arrives (behind the surface, no lookup).
      int m = 0;
      for (std::size_t k = 0; k < n; ++k)
        if (weight[k] > 0) sources[m++] = std::uint32_t(first + k);
      shadows->visibility(sources, m, p, ng, visible);
      for (int j = 0; j < m; ++j) weight[sources[j] - first] *= visible[j];
    }
    for (std::size_t k = 0; k < n; ++k) {
      sum_r += b.r[first + k] * weight[k];
      sum_g += b.g[first + k] * weight[k];
      sum_b += b.b[first + k] * weight[k];
    }
  }
  return Rgb(sum_r * rho.r, sum_g * rho.g, sum_b * rho.b) * kInvPi;
}

}  // namespace radiant::raster
