// Eight cube-map shadow lookups at once in AVX2, chosen at run time (ShadowMaps::Lanes::usable)
// as Embree chooses its kernels, so that one binary runs on any x86-64. The operations and
// their order are visible()'s, lane by lane, without fused multiply-adds: the result equals the
// single lookup to the bit (tests/render/raster/shadow_maps_test.cpp). Only this function is
// compiled for AVX2; it calls nothing that another translation unit could share.

#include "radiant/render/raster/shadow_maps.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace radiant::raster {

#if defined(__x86_64__) || defined(__i386__)
__attribute__((target("avx2"))) void ShadowMaps::visible8(const std::uint32_t* indices, Vec3 p, Vec3 ng, float* out) const {
  const Lanes& l = lanes_;
  const __m256i source = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(indices));
  // Eight consecutive sources (an area light's samples, as the Lambertian loop asks for them)
  // load their arrays directly; any others gather them.
  const std::uint32_t first = indices[0];
  const __m256i run = _mm256_add_epi32(_mm256_set1_epi32(int(first)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  const bool consecutive = _mm256_movemask_epi8(_mm256_cmpeq_epi32(source, run)) == -1;
#define RADIANT_LANE_PS(array) (consecutive ? _mm256_loadu_ps(l.array.data() + first) : _mm256_i32gather_ps(l.array.data(), source, 4))
#define RADIANT_LANE_EPI32(array)                                                                        \
  (consecutive ? _mm256_loadu_si256(reinterpret_cast<const __m256i*>(l.array.data() + first)) \
               : _mm256_i32gather_epi32(l.array.data(), source, 4))
  const __m256 sx = RADIANT_LANE_PS(x), sy = RADIANT_LANE_PS(y), sz = RADIANT_LANE_PS(z);
  const __m256 tpd = RADIANT_LANE_PS(texel_per_depth);
  const __m256 px = _mm256_set1_ps(p.x), py = _mm256_set1_ps(p.y), pz = _mm256_set1_ps(p.z);
  const __m256 nx = _mm256_set1_ps(ng.x), ny = _mm256_set1_ps(ng.y), nz = _mm256_set1_ps(ng.z);
  const __m256 sign_bit = _mm256_set1_ps(-0.0f), zero = _mm256_setzero_ps(), ones = _mm256_set1_ps(1.0f);
  const __m256 dx = _mm256_sub_ps(sx, px), dy = _mm256_sub_ps(sy, py), dz = _mm256_sub_ps(sz, pz);
  const __m256 distance = _mm256_sqrt_ps(
      _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz)));
  const __m256 facing = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, dx), _mm256_mul_ps(ny, dy)), _mm256_mul_ps(nz, dz));
  __m256 offset = _mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(1.5f), tpd), distance);
  offset = _mm256_xor_ps(offset, _mm256_and_ps(_mm256_cmp_ps(facing, zero, _CMP_LT_OQ), sign_bit));
  const __m256 e[3] = {_mm256_sub_ps(_mm256_add_ps(px, _mm256_mul_ps(nx, offset)), sx),
                       _mm256_sub_ps(_mm256_add_ps(py, _mm256_mul_ps(ny, offset)), sy),
                       _mm256_sub_ps(_mm256_add_ps(pz, _mm256_mul_ps(nz, offset)), sz)};
  const __m256 ax = _mm256_andnot_ps(sign_bit, e[0]), ay = _mm256_andnot_ps(sign_bit, e[1]),
               az = _mm256_andnot_ps(sign_bit, e[2]);
  const __m256 mx = _mm256_and_ps(_mm256_cmp_ps(ax, ay, _CMP_GE_OQ), _mm256_cmp_ps(ax, az, _CMP_GE_OQ));
  const __m256 my = _mm256_andnot_ps(mx, _mm256_cmp_ps(ay, az, _CMP_GE_OQ));
  const __m256 mz = _mm256_andnot_ps(_mm256_or_ps(mx, my), _mm256_castsi256_ps(_mm256_set1_epi32(-1)));
  const __m256 w = _mm256_or_ps(_mm256_or_ps(_mm256_and_ps(mx, ax), _mm256_and_ps(my, ay)), _mm256_and_ps(mz, az));
  const __m256 major =
      _mm256_or_ps(_mm256_or_ps(_mm256_and_ps(mx, e[0]), _mm256_and_ps(my, e[1])), _mm256_and_ps(mz, e[2]));
  const __m256 receiver = _mm256_div_ps(ones, w);
  // The face, 2 axis + (major < 0), and the signed components it reads u and v from.
  const __m256i face = _mm256_or_si256(
      _mm256_or_si256(_mm256_and_si256(_mm256_castps_si256(my), _mm256_set1_epi32(2)),
                      _mm256_and_si256(_mm256_castps_si256(mz), _mm256_set1_epi32(4))),
      _mm256_and_si256(_mm256_castps_si256(_mm256_cmp_ps(major, zero, _CMP_LT_OQ)), _mm256_set1_epi32(1)));
  __m256 u = zero, v = zero;
  for (int f = 0; f < 6; ++f) {
    const __m256 is = _mm256_castsi256_ps(_mm256_cmpeq_epi32(face, _mm256_set1_epi32(f)));
    const CubeAxes& c = cube_axes_[f];
    u = _mm256_or_ps(u, _mm256_and_ps(is, _mm256_mul_ps(_mm256_set1_ps(c.u_sign), e[c.u_axis])));
    v = _mm256_or_ps(v, _mm256_and_ps(is, _mm256_mul_ps(_mm256_set1_ps(c.v_sign), e[c.v_axis])));
  }
  const __m256 half = RADIANT_LANE_PS(half), last = RADIANT_LANE_PS(last);
  const __m256 centre = _mm256_sub_ps(half, _mm256_set1_ps(0.5f));
  // min then max with these operands, as clamp_texel: a NaN coordinate becomes 0.
  const __m256 tx = _mm256_max_ps(_mm256_min_ps(last, _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(half, u), receiver), centre)), zero);
  const __m256 ty = _mm256_max_ps(_mm256_min_ps(last, _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(half, v), receiver), centre)), zero);
  const __m256i x0 = _mm256_cvttps_epi32(tx), y0 = _mm256_cvttps_epi32(ty);
  const __m256 fx = _mm256_sub_ps(tx, _mm256_cvtepi32_ps(x0)), fy = _mm256_sub_ps(ty, _mm256_cvtepi32_ps(y0));

  // Each lane's face: where its depths start (-1: no map, lit) and how wide it is.
  const __m256i slot = _mm256_add_epi32(_mm256_mullo_epi32(source, _mm256_set1_epi32(6)), face);
  const __m256i base = _mm256_i32gather_epi32(l.face_offset.data(), slot, 4);
  const __m256i size = RADIANT_LANE_EPI32(size);
  const __m256i has_map = _mm256_cmpgt_epi32(base, _mm256_set1_epi32(-1));
  const __m256 valid = _mm256_and_ps(_mm256_castsi256_ps(has_map),
                                     _mm256_and_ps(_mm256_cmp_ps(w, zero, _CMP_GT_OQ), _mm256_cmp_ps(distance, zero, _CMP_GT_OQ)));
  const __m256i edge = _mm256_sub_epi32(size, _mm256_set1_epi32(1));
  const __m256i index = _mm256_add_epi32(base, _mm256_add_epi32(_mm256_mullo_epi32(y0, size), x0));
  const __m256i step_y = _mm256_and_si256(_mm256_cmpgt_epi32(edge, y0), size);
  // Each row's two texels in one 32-bit load (scale 2: the atlas holds 16-bit codes). On a
  // face's last column the right-hand one belongs to the next row, but there fx is 0 and it
  // weighs nothing, as the single lookup's repeated texel does.
  const int* atlas = reinterpret_cast<const int*>(atlas_.get());
  const __m256i valid_bits = _mm256_castps_si256(valid), low = _mm256_set1_epi32(0xffff);
  const __m256i top_pair = _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), atlas, index, valid_bits, 2);
  const __m256i bottom_pair =
      _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), atlas, _mm256_add_epi32(index, step_y), valid_bits, 2);
  // The receiver's code, as receiver_code(): the face's top less bits(1/w (1 + 1e-5)), shifted.
  const __m256i depth_top = RADIANT_LANE_EPI32(depth_top), depth_shift = RADIANT_LANE_EPI32(depth_shift);
#undef RADIANT_LANE_PS
#undef RADIANT_LANE_EPI32
  const __m256i bits = _mm256_castps_si256(_mm256_mul_ps(receiver, _mm256_set1_ps(1 + 1e-5f)));
  const __m256i code = _mm256_min_epi32(
      _mm256_srlv_epi32(_mm256_max_epi32(_mm256_sub_epi32(depth_top, bits), _mm256_setzero_si256()), depth_shift),
      _mm256_set1_epi32(kNothingDrawn));
  // Lit where the texel's code is not below the receiver's. (No lambdas here: they would not
  // inherit the function's target.)
  const __m256 l00 = _mm256_andnot_ps(_mm256_castsi256_ps(_mm256_cmpgt_epi32(code, _mm256_and_si256(top_pair, low))), ones);
  const __m256 l10 = _mm256_andnot_ps(_mm256_castsi256_ps(_mm256_cmpgt_epi32(code, _mm256_srli_epi32(top_pair, 16))), ones);
  const __m256 l01 = _mm256_andnot_ps(_mm256_castsi256_ps(_mm256_cmpgt_epi32(code, _mm256_and_si256(bottom_pair, low))), ones);
  const __m256 l11 = _mm256_andnot_ps(_mm256_castsi256_ps(_mm256_cmpgt_epi32(code, _mm256_srli_epi32(bottom_pair, 16))), ones);
  const __m256 top = _mm256_add_ps(l00, _mm256_mul_ps(_mm256_sub_ps(l10, l00), fx));
  const __m256 bottom = _mm256_add_ps(l01, _mm256_mul_ps(_mm256_sub_ps(l11, l01), fx));
  const __m256 filtered = _mm256_add_ps(top, _mm256_mul_ps(_mm256_sub_ps(bottom, top), fy));
  _mm256_storeu_ps(out, _mm256_blendv_ps(ones, filtered, valid));
}
#else
void ShadowMaps::visible8(const std::uint32_t* indices, Vec3 p, Vec3 ng, float* out) const {
  for (int k = 0; k < 8; ++k) out[k] = visibility(indices[k], p, ng);
}
#endif

}  // namespace radiant::raster
