// The Lambertian point-source loop eight sources at a time in AVX2 (lambert_point_lights picks
// it at run time where the processor has it). The same sum as the SSE2 loop, taken per lane:
// rho / pi sum_i I_i profile_i max(0, n.w_i) / r_i^2 V_i. Shadow lookups run for all eight
// lanes of a group with any light (a lane behind the surface weighs 0, and its lookup is
// cheaper than sorting it out); a group with none skips them.

#include "radiant/render/raster/point_light_batch.h"

#include <algorithm>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include "radiant/render/raster/shadow_maps.h"

namespace radiant::raster::detail {

#if defined(__x86_64__) || defined(__i386__)
__attribute__((target("avx2"))) Rgb lambert_point_lights_avx2(Rgb rho, Vec3 p, Vec3 ns, Vec3 ng, const PointLightBatch& b,
                                                              const ShadowMaps* shadows) {
  const __m256 px = _mm256_set1_ps(p.x), py = _mm256_set1_ps(p.y), pz = _mm256_set1_ps(p.z);
  const __m256 nx = _mm256_set1_ps(ns.x), ny = _mm256_set1_ps(ns.y), nz = _mm256_set1_ps(ns.z);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f), sign_bit = _mm256_set1_ps(-0.0f);
  __m256 sum_r = zero, sum_g = zero, sum_b = zero;
  alignas(32) float visible[8];
  std::uint32_t sources[8];
  const std::uint32_t last = std::uint32_t(b.count - 1);
  for (std::size_t i = 0; i < b.count; i += 8) {  // the arrays are padded to a multiple of 8
    const __m256 dx = _mm256_sub_ps(_mm256_loadu_ps(&b.x[i]), px), dy = _mm256_sub_ps(_mm256_loadu_ps(&b.y[i]), py),
                 dz = _mm256_sub_ps(_mm256_loadu_ps(&b.z[i]), pz);
    const __m256 r2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz));
    const __m256 valid = _mm256_cmp_ps(r2, zero, _CMP_GT_OQ);
    const __m256 inv_r = _mm256_div_ps(one, _mm256_sqrt_ps(r2));
    const __m256 wx = _mm256_mul_ps(dx, inv_r), wy = _mm256_mul_ps(dy, inv_r), wz = _mm256_mul_ps(dz, inv_r);
    const __m256 cos_r = _mm256_max_ps(
        zero, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, wx), _mm256_mul_ps(ny, wy)), _mm256_mul_ps(nz, wz)));
    const __m256 c = _mm256_xor_ps(
        sign_bit, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(_mm256_loadu_ps(&b.ax[i]), wx), _mm256_mul_ps(_mm256_loadu_ps(&b.ay[i]), wy)),
                                _mm256_mul_ps(_mm256_loadu_ps(&b.az[i]), wz)));
    const __m256 two_sided = _mm256_cmp_ps(_mm256_loadu_ps(&b.two_sided[i]), zero, _CMP_GT_OQ);
    const __m256 isotropic = _mm256_cmp_ps(_mm256_loadu_ps(&b.isotropic[i]), zero, _CMP_GT_OQ);
    const __m256 cosine = _mm256_blendv_ps(_mm256_max_ps(zero, c), _mm256_andnot_ps(sign_bit, c), two_sided);
    const __m256 profile = _mm256_blendv_ps(cosine, one, isotropic);
    // The padding's lanes (sources of no intensity at the origin) weigh nothing: 0 times an
    // overflowing weight near the origin would be NaN.
    const __m256 real = _mm256_castsi256_ps(
        _mm256_cmpgt_epi32(_mm256_set1_epi32(int(b.count)), _mm256_add_epi32(_mm256_set1_epi32(int(i)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7))));
    __m256 weight = _mm256_and_ps(_mm256_and_ps(valid, real), _mm256_div_ps(_mm256_mul_ps(profile, cos_r), r2));
    const __m256 lit = _mm256_cmp_ps(weight, zero, _CMP_GT_OQ);
    if (_mm256_movemask_ps(lit) == 0) continue;
    if (shadows) {
      // The padding's lanes look up a real source; their intensity is 0.
      for (std::uint32_t k = 0; k < 8; ++k) sources[k] = std::min(std::uint32_t(i) + k, last);
      shadows->visibility(sources, 8, p, ng, visible);
      weight = _mm256_mul_ps(weight, _mm256_load_ps(visible));
    }
    sum_r = _mm256_add_ps(sum_r, _mm256_mul_ps(_mm256_loadu_ps(&b.r[i]), weight));
    sum_g = _mm256_add_ps(sum_g, _mm256_mul_ps(_mm256_loadu_ps(&b.g[i]), weight));
    sum_b = _mm256_add_ps(sum_b, _mm256_mul_ps(_mm256_loadu_ps(&b.b[i]), weight));
  }
  alignas(32) float r[8], g[8], bl[8];
  _mm256_store_ps(r, sum_r), _mm256_store_ps(g, sum_g), _mm256_store_ps(bl, sum_b);
  float total_r = 0, total_g = 0, total_b = 0;
  for (int k = 0; k < 8; ++k) total_r += r[k], total_g += g[k], total_b += bl[k];
  return Rgb(total_r * rho.r, total_g * rho.g, total_b * rho.b) * kInvPi;
}
#else
Rgb lambert_point_lights_avx2(Rgb rho, Vec3 p, Vec3 ns, Vec3 ng, const PointLightBatch& b, const ShadowMaps* shadows) {
  return lambert_point_lights_sse(rho, p, ns, ng, b, shadows);
}
#endif

}  // namespace radiant::raster::detail
